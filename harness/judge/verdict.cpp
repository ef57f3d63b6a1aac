#include "verdict.hpp"

#include <cmath>

namespace grader {

namespace {
constexpr int failures_shown = 3;
}

Verdict judge_each_case(const JudgeInput& input, int case_count, const CaseCheck& check,
                        const std::string& summary_when_passed)
{
    std::string shown;
    int failed = 0;
    for (int k = 0; k < case_count; ++k) {
        std::optional<std::string> failure;
        auto const student = input.student.find(k);
        auto const reference = input.reference.find(k);
        if (reference == input.reference.end())
            failure = "case " + std::to_string(k) + ": the reference observations lack this case (rebuild the harness)";
        else if (student == input.student.end())
            failure = "case " + std::to_string(k) + ": no value was observed";
        else {
            try {
                failure = check(k, student->second, reference->second);
            } catch (DecodeError const& e) {
                failure = "case " + std::to_string(k) + ": unreadable value (" + e.what() + ")";
            }
        }
        if (failure) {
            if (++failed <= failures_shown)
                shown += *failure + (failure->back() == '\n' ? "" : "\n");
        }
    }
    if (failed == 0)
        return {true, summary_when_passed.empty()
                          ? std::to_string(case_count) + (case_count == 1 ? " case passed" : " cases passed")
                          : summary_when_passed};
    std::string output = std::to_string(failed) + " of " + std::to_string(case_count) + " cases failed\n" + shown;
    if (failed > failures_shown)
        output += "... and " + std::to_string(failed - failures_shown) + " more\n";
    return {false, output};
}

bool close(float obtained, float expected, double tolerance)
{
    if (std::isnan(obtained) || std::isnan(expected))
        return false;
    if (std::isinf(expected))
        return obtained == expected;
    return std::abs(double(obtained) - double(expected)) <= tolerance * std::max(1.0, std::abs(double(expected)));
}

}  // namespace grader
