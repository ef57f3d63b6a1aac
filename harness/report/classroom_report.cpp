#include "reports.hpp"

#include <fmt/format.h>

namespace grader {

// The shape GitHub Classroom's grading reporter (classroom-resources/autograding-grading-reporter)
// reads from a runner's `result` output, base64-encoded: it adds up the tests' scores.
nlohmann::ordered_json classroom_report(const Report& report)
{
    using ojson = nlohmann::ordered_json;
    ojson tests = ojson::array();
    bool all_passed = true;
    for (ExerciseResult const& exercise : report.exercises)
        for (TestResult const& test : exercise.tests) {
            bool const passed = test.status == Status::passed;
            all_passed = all_passed && passed;
            std::string message = test.output;
            if (!passed && exercise.status != ExerciseStatus::graded)
                message = exercise.message + (message.empty() ? "" : "\n" + message);
            tests.push_back({{"name", exercise.name + "." + test.name},
                             {"status", passed ? "pass" : "fail"},
                             {"score", test.score},
                             {"max_score", test.max_score},
                             {"message", message},
                             {"execution_time", fmt::format("{:.2f}s", test.seconds)}});
        }
    return {{"version", 1}, {"status", all_passed ? "pass" : "fail"}, {"max_score", report.max_score}, {"tests", tests}};
}

}  // namespace grader
