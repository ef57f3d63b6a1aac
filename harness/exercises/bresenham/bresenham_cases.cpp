#include "bresenham_cases.hpp"

#include "cases/case_codec.hpp"
#include "cases/seed.hpp"
#include "cases/variation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace grader::cases::bresenham {

namespace {

// one line per octant, all leaving p: the major axis and both signs vary
std::vector<Line> around(glm::ivec2 p, int major, int minor)
{
    std::vector<Line> lines;
    for (glm::ivec2 d : {glm::ivec2(major, minor), glm::ivec2(minor, major), glm::ivec2(-minor, major),
                         glm::ivec2(-major, minor), glm::ivec2(-major, -minor), glm::ivec2(-minor, -major),
                         glm::ivec2(minor, -major), glm::ivec2(major, -minor)})
        lines.push_back({p, p + d});
    return lines;
}

// Drawn for each student (cases/seed.hpp): lines in any octant, from anywhere in [-20, 20]^2,
// 4 to 40 pixels long along the major axis.
std::vector<Line> drawn_lines()
{
    Draw draw("bresenham.all_octants");
    std::vector<Line> lines;
    while (lines.size() < 4) {
        glm::ivec2 const p0{draw.integer(-20, 20), draw.integer(-20, 20)}, d{draw.integer(-40, 40), draw.integer(-40, 40)};
        if (std::max(std::abs(d.x), std::abs(d.y)) >= 4)
            lines.push_back({p0, p0 + d, "drawn for you"});
    }
    return lines;
}

std::vector<Test> make_tests()
{
    std::vector<Line> octants = around({0, 0}, 7, 3);
    for (Line const& line : around({-4, 9}, 10, 5))  // with ties
        octants.push_back(line);
    std::vector<Line> reversed;
    for (Line const& line : around({3, -2}, 8, 2))  // with ties
        reversed.push_back({line.p1, line.p0});

    return {
        {"single_pixel", {{{0, 0}, {0, 0}}, {{5, -3}, {5, -3}}, {{2, 2}, {3, 2}}, {{2, 2}, {3, 3}}}},
        {"axis_aligned", {{{0, 0}, {8, 0}}, {{8, 2}, {0, 2}}, {{1, 0}, {1, 6}}, {{1, 6}, {1, -2}}}},
        {"diagonals", {{{0, 0}, {5, 5}}, {{0, 0}, {-5, 5}}, {{0, 0}, {-5, -5}}, {{0, 0}, {5, -5}}}},
        {"first_octant", {{{0, 0}, {10, 3}}, {{0, 0}, {10, 5}}, {{0, 0}, {9, 8}}, {{2, 1}, {13, 2}}, {{0, 0}, {6, 4}}}},
        {"all_octants", octants},
        {"long_lines", {{{-300, -200}, {400, 150}}, {{250, -400}, {-150, 333}}, {{0, 0}, {1000, 1}}, {{7, 0}, {6, 999}}}},
        {"endpoints_and_order", reversed},
        {"speed", {}},  // speed_block(): a timed test (the probe's serve_timed, the judge's judge_speed)
    };
}

// Under a seed: each test's lines moved by a drawn translation of up to 50 pixels: the same
// shapes, octants and ties, other pixels.
void move(Test& test, Draw& draw)
{
    glm::ivec2 const shift = drawn_shift(draw, 50);
    for (Line& line : test.lines) {
        line.p0 += shift;
        line.p1 += shift;
        line.note = "moved by (" + std::to_string(shift.x) + ", " + std::to_string(shift.y) + ") for you";
    }
}

}  // namespace

// What a student's program is sent under a seed (cases/sent_cases.hpp): the inputs, not the labels.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Line, p0, p1)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Test, name, lines)

std::vector<Line> speed_block(std::uint64_t seed, std::uint32_t count)
{
    std::vector<Line> lines;
    lines.reserve(count);
    std::uint64_t state = seed;
    auto next = [&] {  // splitmix64
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    };
    for (std::uint32_t k = 0; k < count; ++k) {
        // the k-th line starts at its own place on a large grid: no two lines of a block are the
        // same; and their shapes (p1 - p0, two million of them) too many to compute ahead
        glm::ivec2 const p0(int(k % 256) * 4000 - 512000, int(k / 256) * 4000 - 512000 + int(next() % 64));
        int const major = 20 + int(next() % 1981), minor = int(next() % std::uint64_t(major + 1));
        bool const steep = next() & 1;
        glm::ivec2 d = steep ? glm::ivec2(minor, major) : glm::ivec2(major, minor);
        if (next() & 1)
            d.x = -d.x;
        if (next() & 1)
            d.y = -d.y;
        lines.push_back({p0, p0 + d});
    }
    return lines;
}

const std::vector<Test>& tests()
{
    return tests_for_seed<Test>("bresenham", make_tests, move, "all_octants", &Test::lines, drawn_lines);
}

}  // namespace grader::cases::bresenham
