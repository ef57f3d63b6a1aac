#include "failing_methods.hpp"

#include "grade/grade_submission.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace grader {

namespace fs = std::filesystem;

namespace {

std::string quoted_list(const std::vector<std::string>& names)
{
    std::string text;
    for (std::string const& name : names)
        text += (text.empty() ? "\"" : ", \"") + name + "\"";
    return text;
}

}  // namespace

// What each charted exercise's tests say of the student's code (its timed tests aside: a chart of
// speed shows speed): "fails its tests: N of M passed", or nothing when it passes them all.
std::map<std::string, std::string> failing_exercises(const Toolchain& toolchain, const fs::path& source,
                                                     const std::vector<std::string>& exercises)
{
    Rubric const rubric = load_rubric(toolchain.repository / "grader.json");
    GradeOptions options;
    options.source_dir = source;
    for (std::string const& e : exercises)
        if (rubric.find(e))
            options.exercises.push_back(e);
    std::map<std::string, std::string> failing;
    if (options.exercises.empty())
        return failing;
    for (ExerciseResult const& e : grade_submission(toolchain, rubric, options).exercises) {
        RubricExercise const* rules = rubric.find(e.name);
        int passed = 0, counted = 0;
        for (TestResult const& t : e.tests) {
            auto const rule = std::find_if(rules->tests.begin(), rules->tests.end(), [&](auto& r) { return r.name == t.name; });
            if (rule != rules->tests.end() && rule->timed)
                continue;
            ++counted;
            passed += t.status == Status::passed;
        }
        if (passed < counted)
            failing[e.name] = fmt::format("fails its tests: {} of {} passed", passed, counted);
    }
    return failing;
}

// The student's series of an exercise that fails its tests are drawn apart, and a chart says why
// the student has no points where they have none.
void mark_what_fails(Chart& chart, const std::map<std::string, std::string>& failing)
{
    auto const fails = failing.find(chart.exercise);
    bool const unmeasured = std::any_of(chart.notes.begin(), chart.notes.end(),
                                        [](const std::string& n) { return n.rfind("your code could not be measured", 0) == 0; });
    std::vector<std::string> marked, empty;
    for (ChartSeries& s : chart.series) {
        if (!is_students(s))
            continue;
        if (fails != failing.end()) {
            s.failing = fails->second;
            marked.push_back(s.name);
        }
        if (s.points.empty() && !unmeasured)
            empty.push_back(s.name);
    }
    if (!marked.empty())
        chart.notes.push_back(fmt::format("{} {}: drawn grey and hollow, and kept off the Pareto front ({})",
                                          chart.exercise, fails->second, quoted_list(marked)));
    if (!empty.empty())
        chart.notes.push_back(fmt::format("no points for {}: your code gave no value this chart can draw{}", quoted_list(empty),
                                          fails != failing.end() ? " (" + chart.exercise + " " + fails->second + ")" : ""));
}

}  // namespace grader
