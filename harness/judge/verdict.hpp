// What a judge decides about one test, and the loop that most judges share: each case checked
// on its own, the test passed when every case is.
#pragma once

#include "images/compare_images.hpp"
#include "judge/results.hpp"
#include "observation/codec.hpp"
#include "run/run_test_program.hpp"

#include <functional>
#include <map>
#include <optional>
#include <string>

namespace grader {

using Values = std::map<int, json>;  // by case index

struct JudgeInput {
    const std::string& test;
    const Values& student;
    const Values& reference;  // what the reference solution gave on the same cases
    std::optional<double> tolerance;  // from grader.json; the judge's default when absent
    ImageTolerance image_tolerance = {};
    SpeedBounds speed = {};
    const std::vector<TimedBlock>* blocks = nullptr;  // a timed test's (run/timed_comparison.hpp)
    double tolerance_or(double fallback) const { return tolerance.value_or(fallback); }
};

struct Verdict {
    Verdict(bool passed = false, std::string output = "", std::optional<double> fraction = std::nullopt,
            std::optional<RenderOutcome> render = std::nullopt)
        : passed(passed), output(std::move(output)), fraction(fraction), render(std::move(render))
    {
    }
    bool passed;
    std::string output;
    std::optional<double> fraction;  // of the points, when partial credit is given (renders, speed)
    std::optional<double> speed_ratio;  // a speed test's: the student's time over the reference's
    std::optional<RenderOutcome> render;
};

// check(k, student, reference) returns a message when case k fails. Cases without a value from
// the student fail; a value the judge cannot read fails with the reason. Shows the first few
// failures, then how many more there are.
using CaseCheck = std::function<std::optional<std::string>(int, const json&, const json&)>;
Verdict judge_each_case(const JudgeInput& input, int case_count, const CaseCheck& check,
                        const std::string& summary_when_passed = "");

// |obtained - expected| <= tolerance * max(1, |expected|); NaN is never close.
bool close(float obtained, float expected, double tolerance);
template <int N>
bool close(const glm::vec<N, float>& obtained, const glm::vec<N, float>& expected, double tolerance)
{
    for (int k = 0; k < N; ++k)
        if (!close(obtained[k], expected[k], tolerance))
            return false;
    return true;
}
template <int N>
bool close(const glm::mat<N, N, float>& obtained, const glm::mat<N, N, float>& expected, double tolerance)
{
    for (int c = 0; c < N; ++c)
        if (!close(obtained[c], expected[c], tolerance))
            return false;
    return true;
}

}  // namespace grader
