#include "judge/verdict.hpp"

#include "exercises/bresenham/bresenham_cases.hpp"
#include "cases/find_test.hpp"
#include "judge/raster_picture.hpp"
#include "judge/show.hpp"
#include "judge/speed_score.hpp"
#include "observation/timed_protocol.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace grader {

namespace {

using namespace cases::bresenham;
using glm::ivec2;

int sign(int x) { return (x > 0) - (x < 0); }

// The contract's properties of a line's pixels; the first one broken, if any.
std::optional<std::string> broken_property(Line const& line, const std::vector<ivec2>& pixels)
{
    ivec2 const d = line.p1 - line.p0;
    bool const x_major = std::abs(d.x) >= std::abs(d.y);
    int const major = x_major ? 0 : 1, minor = 1 - major;
    std::size_t const count = std::size_t(std::max(std::abs(d.x), std::abs(d.y))) + 1;

    if (pixels.size() != count)
        return fmt::format("{} pixels, expected {} (one per step along the major axis, both ends included)",
                           pixels.size(), count);
    if (pixels.front() != line.p0)
        return "the first pixel is " + show(pixels.front()) + ", not p0";
    if (pixels.back() != line.p1)
        return "the last pixel is " + show(pixels.back()) + ", not p1";
    for (std::size_t k = 0; k + 1 < pixels.size(); ++k) {
        ivec2 const step = pixels[k + 1] - pixels[k];
        if (step[major] != sign(d[major]) || (step[minor] != 0 && step[minor] != sign(d[minor])))
            return fmt::format("pixels {} and {}, {} then {}: each step must move one pixel along the major axis "
                               "towards p1 (and at most one along the other)",
                               k, k + 1, show(pixels[k]), show(pixels[k + 1]));
    }
    for (std::size_t k = 0; k < pixels.size(); ++k) {
        double const ideal =
            line.p0[minor] + double(pixels[k][major] - line.p0[major]) * d[minor] / double(d[major] == 0 ? 1 : d[major]);
        double const distance = std::abs(pixels[k][minor] - ideal);
        if (distance > 0.5 + 1e-9)
            return fmt::format("pixel {} {} is {:.3g} from the ideal line along {} (at most 1/2)", k, show(pixels[k]),
                               distance, minor == 0 ? "x" : "y");
    }
    return std::nullopt;
}

PixelSet as_set(const std::vector<ivec2>& pixels) { return PixelSet(pixels.begin(), pixels.end()); }

}  // namespace

// Speed counts only for right answers: every sampled line must have the contract's properties.
Verdict judge_speed(const JudgeInput& input)
{
    if (!input.blocks)
        return {false, "the speed test was not timed"};
    std::vector<Line> lines;  // the current block's, drawn again from its seed
    std::uint64_t drawn_from = 0;
    std::optional<std::string> const wrong =
        first_wrong_output(*input.blocks, [&](const TimedBlock& block, std::uint32_t index, std::string_view output) {
            if (lines.empty() || drawn_from != block.seed) {
                lines = speed_block(block.seed, block.count);
                drawn_from = block.seed;
            }
            Line const& line = lines.at(index);
            std::vector<ivec2> const pixels = timed::elements_of<ivec2>(output);
            std::optional<std::string> problem = broken_property(line, pixels);
            if (problem)
                *problem = fmt::format("bresenham(p0={}, p1={}): {}", show(line.p0), show(line.p1), *problem);
            return problem;
        });
    if (wrong)
        return {false, "speed counts only for right lines: " + *wrong};
    return score_speed(*input.blocks, input.speed, "lines");
}

Verdict judge_bresenham(const JudgeInput& input)
{
    if (input.test == "speed")
        return judge_speed(input);
    Test const& test = cases::find_test(tests(), input.test);
    auto const pixels_of = [](const json& j) { return decode_vector(j, [](const json& p) { return decode_vec<2, int>(p); }); };
    int same_as_reference = 0;

    Verdict verdict = judge_each_case(input, int(test.lines.size()), [&](int k, const json& s, const json& r) -> std::optional<std::string> {
        Line const& line = test.lines[k];
        std::vector<ivec2> const got = pixels_of(s), reference = pixels_of(r);
        if (got == reference)
            ++same_as_reference;
        std::optional<std::string> const problem = broken_property(line, got);
        if (!problem)
            return std::nullopt;
        std::string message = fmt::format("case {}{}: bresenham(p0={}, p1={}): {}\n", k, line.note.empty() ? "" : " (" + line.note + ")",
                                          show(line.p0), show(line.p1), *problem);
        std::string const picture = raster_picture(as_set(reference), as_set(got));
        if (!picture.empty())
            message += "  the reference's pixels against yours (ties may be broken either way):\n" + picture;
        return message;
    });
    if (verdict.passed)
        verdict.output = fmt::format("{} lines with all the properties; {} of them exactly as the reference draws them",
                                     test.lines.size(), same_as_reference);
    return verdict;
}

}  // namespace grader
