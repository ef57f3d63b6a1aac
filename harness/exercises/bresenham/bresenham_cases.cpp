#include "bresenham_cases.hpp"

#include "cases/seed.hpp"
#include "cases/variation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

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
// 4 to 400 pixels long along the major axis (more shapes than a table could hold).
std::vector<Line> drawn_lines()
{
    Draw draw("bresenham.all_octants");
    std::vector<Line> lines;
    while (lines.size() < 4) {
        glm::ivec2 const p0{draw.integer(-20, 20), draw.integer(-20, 20)}, d{draw.integer(-400, 400), draw.integer(-400, 400)};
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

// A line's shape p1 - p0 made longer by a drawn 60 to 8 major + 200 steps (more shapes than a
// table could hold), keeping what the case is there for: its
// octant (the signs, which axis is major), whether it is axis-aligned or diagonal, and whether it
// has ties (a pixel where the ideal line passes halfway between two: when major / gcd(major,
// minor) is even; kept with an even major and an odd minor, lost with an odd major). The slope
// changes: the pixels are not the public line's, nor those repeated. Shapes of one step or none
// stay as they are.
glm::ivec2 lengthened(glm::ivec2 d, Draw& draw)
{
    bool const x_major = std::abs(d.x) >= std::abs(d.y);
    int const major = std::abs(x_major ? d.x : d.y), minor = std::abs(x_major ? d.y : d.x);
    if (major <= 1)
        return d;
    int new_major = major + draw.integer(60, 8 * major + 200), new_minor = 0;  // 60 steps longer at least
    if (minor == major) {
        new_minor = new_major;
    } else if (minor != 0) {
        bool const ties = (major / std::gcd(major, minor)) % 2 == 0;
        new_major += (new_major % 2 == 0) != ties;  // even with ties, odd without
        new_minor = std::clamp(int(std::lround(double(minor) * new_major / major)), 1, new_major - 1);
        if (ties && new_minor % 2 == 0)
            new_minor += new_minor + 1 < new_major ? 1 : -1;
    }
    glm::ivec2 const sign{d.x < 0 ? -1 : 1, d.y < 0 ? -1 : 1};
    return x_major ? sign * glm::ivec2(new_major, new_minor) : sign * glm::ivec2(new_minor, new_major);
}

// Under a seed: each line lengthened (its shape, above) and moved by a drawn translation of up
// to 50 pixels.
void move(Test& test, Draw& draw)
{
    glm::ivec2 const shift = drawn_shift(draw, 50);
    for (Line& line : test.lines) {
        glm::ivec2 const d = lengthened(line.p1 - line.p0, draw);
        line.p0 += shift;
        line.p1 = line.p0 + d;
        line.note = "lengthened and moved by (" + std::to_string(shift.x) + ", " + std::to_string(shift.y) + ") for you";
    }
}

}  // namespace


std::vector<Line> speed_block(std::uint64_t seed, std::uint32_t count)
{
    std::vector<Line> lines;
    lines.reserve(count);
    cases::SplitMix64 random(seed);
    auto next = [&] { return random.next(); };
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
