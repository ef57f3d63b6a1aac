#include "seed.hpp"

namespace grader::cases {

namespace {
std::uint64_t current_seed = 0;
}

void set_seed(std::uint64_t seed) { current_seed = seed; }
std::uint64_t seed() { return current_seed; }

std::uint64_t seed_of(const std::string& text)
{
    if (text.empty())
        return 0;
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : text)
        h = (h ^ c) * 0x100000001b3ull;
    return h == 0 ? 1 : h;
}

Draw::Draw(const std::string& test) : random_(current_seed ^ seed_of(test)) {}

std::uint64_t Draw::next() { return random_.next(); }

double Draw::uniform(double low, double high)
{
    return low + (high - low) * double(next() >> 11) * 0x1.0p-53;
}

int Draw::integer(int low, int high)
{
    return low + int(next() % std::uint64_t(high - low + 1));
}

}  // namespace grader::cases
