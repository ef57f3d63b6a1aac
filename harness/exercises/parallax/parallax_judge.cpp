#include "judge/render_judge.hpp"
#include "judge/verdict.hpp"

#include "exercises/parallax/parallax_cases.hpp"
#include "scenes/height_field.hpp"
#include "judge/show.hpp"
#include "judge/speed_score.hpp"
#include "observation/timed_protocol.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

namespace grader {


namespace {

using namespace cases::parallax;

std::string call(Function function, Case const& c)
{
    if (function == Function::parallax_uv)
        return fmt::format("parallax_uv(uv={}, V_tangent={}, height_scale={})", show(c.uv), show(c.V), show(c.height_scale));
    return fmt::format("steep_parallax_uv(uv={}, V_tangent={}, height_scale={}, steps={})", show(c.uv), show(c.V),
                       show(c.height_scale), c.steps);
}

// The share of fragments within 0.01 (in uv) of the exact visible point, and the worst error.
struct Accuracy {
    int within = 0, count = 0;
    double worst = 0, mean = 0;
};

Accuracy accuracy(const UnitTest& test, const Values& values)
{
    Accuracy a;
    for (int k = 0; k < int(test.cases.size()); ++k) {
        auto const it = values.find(k);
        if (it == values.end())
            continue;
        Case const& c = test.cases[k];
        glm::vec2 const got = decode_vec<2, float>(it->second);
        double const error =
            glm::length(got - exact_visible_uv(two_bumps, c.uv, c.V, c.height_scale, two_bumps_steepest_slope));
        double const e = std::isfinite(error) ? error : 1e9;
        a.within += e <= 0.01;
        a.worst = std::max(a.worst, e);
        a.mean += e;
        ++a.count;
    }
    a.mean /= std::max(1, a.count);
    return a;
}

Verdict judge_unit_test(const UnitTest& test, const JudgeInput& input)
{
    double const tolerance = input.tolerance_or(1e-3);
    Verdict verdict = judge_each_case(input, int(test.cases.size()), [&](int k, const json& s, const json& r) -> std::optional<std::string> {
        glm::vec2 const got = decode_vec<2, float>(s), expected = decode_vec<2, float>(r);
        Case const& c = test.cases[k];
        // the offsets compared, not the uvs: a tolerance relative to a uv moved by whole periods
        // (a seed's, or a uv outside [0, 1]) would grow with it
        if (close(got - c.uv, expected - c.uv, tolerance))
            return std::nullopt;
        return fmt::format("case {} ({}): {}\n    expected {}\n    got      {}", k, c.label.empty() ? test.label : c.label,
                           call(test.function, c), show(expected), show(got));
    });
    if (!test.visible_crossing)
        return verdict;

    // the contract's accuracy: the visible crossing, against the exact intersection
    Accuracy const yours = accuracy(test, input.student), reference = accuracy(test, input.reference);
    std::string const report = fmt::format(
        "against the exact ray/height-field intersection: {} of {} fragments within 0.01 in uv (mean error {:.4f}, "
        "worst {:.4f}); the reference: {} of {}\n",
        yours.within, yours.count, yours.mean, yours.worst, reference.within, reference.count);
    bool const accurate = yours.count > 0 && yours.within >= int(0.95 * double(test.cases.size()));
    if (!accurate)
        return {false, report + "the march must find the crossing nearest the eye: the notes' loop, which walks up from "
                                "the base, shows a point the first bump hides\n" + (verdict.passed ? "" : verdict.output)};
    verdict.output = report + verdict.output;
    return verdict;
}

std::string speed_scene(const SpeedFrame& frame)
{
    return fmt::format("one {}x{} frame of the brick plane, seen at {:g} degrees from its normal from {:g} away, turned "
                       "{:g} degrees about it, steep_parallax_uv() with {} steps, height_scale {:.4f}",
                       speed_size, speed_size, speed_view_degrees, speed_eye_distance, frame.azimuth_degrees, speed_steps,
                       frame.height_scale);
}

// A pixel of the student's row is right when within `threshold` (every channel) of the reference's
// at its place or one beside it (an edge one pixel over); the sampled row is wrong when more than
// 1 % of its pixels are not (two correct marches differ on a few pixels where the march meets a
// crossing by a hair).
std::optional<std::string> check_speed_row(const TimedBlock& block, std::uint32_t row, std::string_view output,
                                           int threshold)
{
    auto const reference = block.reference_sample.find(row);
    if (reference == block.reference_sample.end())
        return "the reference's row is missing (the grader's fault)";
    std::size_t const width = std::size_t(speed_size) * 4;
    std::string const head = fmt::format("{}, row {}: ", speed_scene(speed_frame(block.seed)), row);
    if (output.size() != width)
        return head + fmt::format("{} bytes, where a row of RGBA pixels is {}", output.size(), width);
    auto const channel = [](std::string_view bytes, std::size_t k) { return int(static_cast<unsigned char>(bytes[k])); };
    auto const close_at = [&](std::size_t x, std::size_t at) {
        for (std::size_t c = 0; c < 4; ++c)
            if (std::abs(channel(output, 4 * x + c) - channel(reference->second, 4 * at + c)) > threshold)
                return false;
        return true;
    };
    int wrong = 0;
    std::optional<std::size_t> first;
    for (std::size_t x = 0; x < std::size_t(speed_size); ++x) {
        bool const right = close_at(x, x) || (x > 0 && close_at(x, x - 1)) || (x + 1 < std::size_t(speed_size) && close_at(x, x + 1));
        if (right)
            continue;
        ++wrong;
        first = first.value_or(x);
    }
    if (100 * wrong <= speed_size)
        return std::nullopt;
    auto const rgb = [&](std::string_view bytes, std::size_t x) {
        return fmt::format("({}, {}, {})", channel(bytes, 4 * x), channel(bytes, 4 * x + 1), channel(bytes, 4 * x + 2));
    };
    return head + fmt::format("{} of its {} pixels differ from the reference's by more than {} levels; at x = {}: yours "
                              "{}, the reference's {}",
                              wrong, speed_size, threshold, *first, rgb(output, *first), rgb(reference->second, *first));
}

// Speed counts only for right frames: every sampled row must be the reference's.
Verdict judge_speed(const JudgeInput& input)
{
    if (!input.blocks)
        return {false, "the speed test was not timed"};
    std::optional<std::string> const wrong =
        first_wrong_output(*input.blocks, [&](const TimedBlock& block, std::uint32_t row, std::string_view output) {
            return check_speed_row(block, row, output, input.image_tolerance.pixel_threshold);
        });
    if (wrong)
        return {false, "speed counts only for right frames: " + *wrong + "\n"};
    Verdict verdict = score_speed(*input.blocks, input.speed,
                                  fmt::format("rows (one {}x{} frame of the brick plane, steep parallax with {} steps, "
                                              "its view turned and height_scale drawn for each block)",
                                              speed_size, speed_size, speed_steps));
    verdict.output += "The time is llvmpipe's, drawing the frame on the CPU in your program's own thread: your "
                      "shader's work, and the draw's around it, which is the same for both.\n";
    if (!verdict.passed && verdict.speed_ratio && *verdict.speed_ratio > input.speed.full_marks_at)
        verdict.output += "The reference marches from t = 1 down and stops at the first sample under the height field, "
                          "one texture read a step; what costs more: a march that goes on after the crossing, more "
                          "steps than `steps`, the march or the height read done again, a loop within the loop\n";
    return verdict;
}

}  // namespace

// A block of the speed test that the student's program did not finish: what it drew, and what
// makes a shader that slow.
std::string parallax_unfinished_block(const std::string& test, const TimedBlock& block)
{
    if (test != speed_test)
        return "";
    std::string const reference =
        block.reference_seconds > 0
            ? fmt::format(", where the reference's takes {:.1f} ms (its fastest frame here): yours took over {:.0f}x its "
                          "time",
                          1000 * block.reference_seconds, block.student_seconds / block.reference_seconds)
            : "";
    return fmt::format("The block was {}: yours used more than {:g} s of CPU time{}. The march takes at most `steps` "
                       "samples of the height map a fragment, and stops at the first under the height field: a loop "
                       "whose count does not come from `steps`, or that does not end, is what costs that much.",
                       speed_scene(speed_frame(block.seed)), block.student_seconds, reference);
}

Verdict judge_parallax(const JudgeInput& input)
{
    if (input.test == speed_test)
        return judge_speed(input);
    for (UnitTest const& test : unit_tests())
        if (test.name == input.test)
            return judge_unit_test(test, input);
    for (RenderTest const& test : render_tests())
        if (test.name == input.test) {
            std::string const moved =  // by the seed (parallax_cases.cpp): say where the eye is now
                test.azimuth_degrees == 0 ? ""
                                          : fmt::format("; your seed moved the eye to {:.1f} degrees from the normal, "
                                                        "turned {:.1f} about it",
                                                        test.view_degrees, test.azimuth_degrees);
            return judge_render_image(
                fmt::format("a brick plane {}x{} ({}): {}{}", test.width, test.height, test.name, test.shows, moved), input);
        }
    throw std::out_of_range("no parallax test named " + input.test);
}

}  // namespace grader
