#include "reports.hpp"

#include <fmt/format.h>

namespace grader {

nlohmann::ordered_json gradescope_report(const Report& report)
{
    using ojson = nlohmann::ordered_json;
    ojson tests = ojson::array();
    std::string summary;
    for (std::string const& note : report.notes)
        summary += note + "\n";
    if (!report.seed.empty())
        summary += "The cases labelled \"drawn for you\" were drawn from " + report.seed + "\n";
    for (std::size_t e = 0; e < report.exercises.size(); ++e) {
        ExerciseResult const& exercise = report.exercises[e];
        // what a student sees: hidden tests count in no line of theirs
        double shown = 0, shown_max = 0;
        bool hidden = false;
        for (TestResult const& test : exercise.tests) {
            bool const secret = test.visibility == Visibility::hidden;
            hidden = hidden || secret;
            shown += secret ? 0 : test.score;
            shown_max += secret ? 0 : test.max_score;
        }
        summary += fmt::format("{}: {:g}/{:g}{}{}\n", exercise.name, shown, shown_max, hidden ? " and hidden tests" : "",
                               exercise.status == ExerciseStatus::graded ? "" : " (" + exercise.message + ")");
        for (std::size_t t = 0; t < exercise.tests.size(); ++t) {
            TestResult const& test = exercise.tests[t];
            std::string output = test.output;
            if (test.status != Status::passed && test.status != Status::failed)
                output = std::string(to_string(test.status)) + ": " + output;
            tests.push_back({{"name", exercise.name + "." + test.name},
                             {"number", fmt::format("{}.{}", e + 1, t + 1)},
                             {"score", test.score},
                             {"max_score", test.max_score},
                             {"status", test.status == Status::passed ? "passed" : "failed"},
                             {"output", output},
                             {"output_format", "text"},
                             {"visibility", to_string(test.visibility)}});
        }
    }
    return {{"score", report.score},
            {"execution_time", report.execution_time},
            {"output", summary},
            {"output_format", "text"},
            {"visibility", "visible"},
            {"stdout_visibility", "hidden"},
            {"tests", tests}};
}

}  // namespace grader
