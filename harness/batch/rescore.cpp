#include "rescore.hpp"

#include "batch/content_key.hpp"
#include "files/text_files.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

namespace grader {

std::string rubric_run_key(const std::filesystem::path& rubric_file)
{
    // the file was loaded (validated) before: its levels are grader.json's (rubric/rubric.cpp). In
    // its order: the tests run in the rubric's order, in one process, and a program with state, or
    // one stopped after two timeouts, answers differently in another (red team 20)
    nlohmann::ordered_json rubric = nlohmann::ordered_json::parse(read_text(rubric_file));
    rubric.erase("course");
    rubric.erase("description");
    rubric.erase("similarity");  // what the similarity report flags: nothing of the grading
    if (rubric.contains("exercises"))
        for (auto& [name, exercise] : rubric["exercises"].items()) {
            exercise.erase("description");
            exercise.erase("visibility");
            if (exercise.contains("tests"))
                for (auto& [test_name, test] : exercise["tests"].items())
                    for (char const* scoring_only : {"points", "description", "visibility"})
                        test.erase(scoring_only);
        }
    return text_key(rubric.dump());
}

std::optional<Report> rescore(const Report& stored, const Rubric& rubric)
{
    Report report = stored;
    report.rubric = rubric.path.string();
    report.score = report.max_score = 0;
    for (ExerciseResult& exercise : report.exercises) {
        RubricExercise const* rules = rubric.find(exercise.name);
        if (!rules || rules->tests.size() != exercise.tests.size())
            return std::nullopt;
        exercise.score = exercise.max_score = 0;
        for (TestResult& test : exercise.tests) {
            auto const rule = std::find_if(rules->tests.begin(), rules->tests.end(),
                                           [&](const RubricTest& t) { return t.name == test.name; });
            if (rule == rules->tests.end() || (test.max_score <= 0 && rule->points > 0))
                return std::nullopt;
            double const fraction = test.max_score > 0 ? test.score / test.max_score : 0;
            test.score = rule->points * fraction;
            test.max_score = rule->points;
            test.visibility = rule->visibility;
            exercise.score += test.score;
            exercise.max_score += test.max_score;
        }
        report.score += exercise.score;
        report.max_score += exercise.max_score;
    }
    return report;
}

}  // namespace grader
