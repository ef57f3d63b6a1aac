#include "judge/render_judge.hpp"
#include "judge/verdict.hpp"

#include "exercises/parallax/parallax_cases.hpp"
#include "scenes/height_field.hpp"
#include "judge/show.hpp"

#include <fmt/format.h>

#include <cmath>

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
        double const error = glm::length(got - exact_visible_uv(two_bumps, c.uv, c.V, c.height_scale));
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

}  // namespace

Verdict judge_parallax(const JudgeInput& input)
{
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
