#include "seed.hpp"

namespace grader::cases {

namespace {
std::uint64_t current_seed = 0;
std::map<std::string, std::uint64_t> exercise_seeds;
}

void set_seed(std::uint64_t seed)
{
    current_seed = seed;
    exercise_seeds.clear();
}

void set_exercise_seed(const std::string& exercise, std::uint64_t seed) { exercise_seeds[exercise] = seed; }

std::uint64_t seed(const std::string& exercise)
{
    auto const it = exercise_seeds.find(exercise);
    return it == exercise_seeds.end() ? current_seed : it->second;
}

std::uint64_t seed_of(const std::string& text)
{
    if (text.empty())
        return 0;
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (unsigned char c : text)
        h = (h ^ c) * 0x100000001b3ull;
    return h == 0 ? 1 : h;
}

Draw::Draw(const std::string& test) : random_(seed(test.substr(0, test.find('.'))) ^ seed_of(test)) {}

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
