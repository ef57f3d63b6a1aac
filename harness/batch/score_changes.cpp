#include "score_changes.hpp"

#include <fmt/format.h>

#include <map>

namespace grader {

namespace {

struct TestScore {
    double score = 0, max_score = 0;
    std::string status;
};

std::map<std::pair<std::string, std::string>, TestScore> tests_of(const Report& report)
{
    std::map<std::pair<std::string, std::string>, TestScore> tests;
    for (ExerciseResult const& e : report.exercises)
        for (TestResult const& t : e.tests)
            tests[{e.name, t.name}] = {t.score, t.max_score, to_string(t.status)};
    return tests;
}

}  // namespace

std::vector<ScoreChange> score_changes(const Report& before, const Report& after)
{
    auto const old_tests = tests_of(before), new_tests = tests_of(after);
    std::vector<ScoreChange> changes;
    for (auto const& [key, now] : new_tests) {
        auto const was = old_tests.find(key);
        if (was == old_tests.end()) {
            if (now.score != 0 || now.max_score != 0)
                changes.push_back({key.first, key.second, 0, now.score,
                                   fmt::format("a new test in the rubric, worth {:g}", now.max_score)});
            continue;
        }
        TestScore const& then = was->second;
        if (then.score == now.score)
            continue;
        std::string why;
        if (then.max_score != now.max_score)
            why = fmt::format("the rubric gives it {:g} points, was {:g}", now.max_score, then.max_score);
        if (then.status != now.status)
            why += (why.empty() ? "" : "; ") + fmt::format("now {}, was {}", now.status, then.status);
        if (why.empty())
            why = "a partial score moved (a tolerance or a threshold changed, or the submission did)";
        changes.push_back({key.first, key.second, then.score, now.score, why});
    }
    for (auto const& [key, then] : old_tests)
        if (!new_tests.count(key) && then.score != 0)
            changes.push_back({key.first, key.second, then.score, 0, "no longer in the rubric (or not graded this time)"});
    return changes;
}

std::string describe(const ScoreChange& change)
{
    return fmt::format("{}.{}: {:g} -> {:g} ({})", change.exercise, change.test, change.before, change.after, change.why);
}

}  // namespace grader
