#include "class_summary.hpp"

#include "batch/student_problems.hpp"

#include "batch/content_key.hpp"
#include "batch/student_outcome_json.hpp"
#include "files/csv.hpp"
#include "files/text_files.hpp"

#include <fmt/format.h>

#include <fstream>

namespace grader {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

// The score the report gives a test, or of an exercise (test empty); 0 when absent.
double score_in(const std::optional<Report>& report, const std::string& exercise, const std::string& test = "")
{
    if (!report)
        return 0;
    for (ExerciseResult const& e : report->exercises) {
        if (e.name != exercise)
            continue;
        if (test.empty())
            return e.score;
        for (TestResult const& t : e.tests)
            if (t.name == test)
                return t.score;
    }
    return 0;
}

const TestResult* test_in(const std::optional<Report>& report, const std::string& exercise, const std::string& test)
{
    if (report)
        for (ExerciseResult const& e : report->exercises)
            if (e.name == exercise)
                for (TestResult const& t : e.tests)
                    if (t.name == test)
                        return &t;
    return nullptr;
}

// An exercise's timed tests: each one's ratio (null when it did not time both), its bounds and
// points; the speed chart (class_speed_chart.hpp) reads them.
ojson speed_of(const std::optional<Report>& report, const RubricExercise& e)
{
    ojson speed = ojson::object();
    for (RubricTest const& t : e.tests)
        if (t.timed) {
            TestResult const* result = test_in(report, e.name, t.name);
            speed[t.name] = {{"ratio", result && result->speed_ratio ? ojson(*result->speed_ratio) : ojson()},
                             {"score", result ? result->score : 0.0}, {"max_score", t.points},
                             {"full_marks_at", t.speed.full_marks_at}, {"zero_marks_at", t.speed.zero_marks_at}};
        }
    return speed;
}

std::vector<const RubricExercise*> graded(const BatchResult& batch, const Rubric& rubric)
{
    std::vector<const RubricExercise*> exercises;
    for (RubricExercise const& e : rubric.exercises)
        for (StudentOutcome const& s : batch.students)
            if (s.report) {
                bool const in_report = std::any_of(s.report->exercises.begin(), s.report->exercises.end(),
                                                   [&](auto const& r) { return r.name == e.name; });
                if (in_report) {
                    exercises.push_back(&e);
                    break;
                }
            }
    return exercises;
}

}  // namespace

ojson class_summary(const BatchResult& batch, const Rubric& rubric)
{
    std::vector<const RubricExercise*> const exercises = graded(batch, rubric);
    ojson students = ojson::array();
    for (StudentOutcome const& s : batch.students) {
        ojson per_exercise = ojson::object();
        for (RubricExercise const* e : exercises) {
            ojson tests = ojson::object();
            for (RubricTest const& t : e->tests)
                tests[t.name] = score_in(s.report, e->name, t.name);
            per_exercise[e->name] = {{"score", score_in(s.report, e->name)}, {"max_score", e->max_score()}, {"tests", tests}};
            if (ojson speed = speed_of(s.report, *e); !speed.empty())
                per_exercise[e->name]["speed"] = std::move(speed);
        }
        ojson student = student_outcome_json(s);
        ojson problems = ojson::array();
        for (StudentProblem const& p : problems_of(s))
            problems.push_back({{"kind", p.kind}, {"where", p.where}, {"exercises", p.exercises}});
        student["problems"] = problems;
        student["score"] = s.report ? s.report->score : 0.0;
        student["max_score"] = s.report ? s.report->max_score : 0.0;
        student["exercises"] = per_exercise;
        students.push_back(student);
    }
    return {{"rubric", rubric.path.string()}, {"rubric_key", files_key({rubric.path})},
            {"shard", batch.shard}, {"submissions", batch.students.size()},
            {"seconds", batch.seconds},
            {"not_submissions", batch.ignored}, {"students", students}};
}

void write_class_summary(const BatchResult& batch, const Rubric& rubric, const fs::path& out)
{
    write_text(out / "summary.json", class_summary(batch, rubric).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");

    std::vector<const RubricExercise*> const exercises = graded(batch, rubric);
    std::string csv = "student,score,max_score,state,problems";
    for (RubricExercise const* e : exercises)
        csv += "," + e->name;
    for (RubricExercise const* e : exercises)
        for (RubricTest const& t : e->tests)
            csv += "," + e->name + "." + t.name;
    csv += "\n";
    for (StudentOutcome const& s : batch.students) {
        csv += fmt::format("{},{:g},{:g},{}", csv_field(s.source.student), s.report ? s.report->score : 0.0,
                           s.report ? s.report->max_score : rubric.max_score(),
                           csv_field(s.failed ? "failed: " + s.error : s.state));
        csv += "," + csv_field(problems_text(problems_of(s)));
        for (RubricExercise const* e : exercises)
            csv += fmt::format(",{:g}", score_in(s.report, e->name));
        for (RubricExercise const* e : exercises)
            for (RubricTest const& t : e->tests)
                csv += fmt::format(",{:g}", score_in(s.report, e->name, t.name));
        csv += "\n";
    }
    write_text(out / "summary.csv", csv);

    std::string changes;
    for (StudentOutcome const& s : batch.students)
        for (ScoreChange const& c : s.changes)
            changes += s.source.student + ": " + describe(c) + "\n";
    fs::remove(out / "changes.txt");
    if (!changes.empty())
        write_text(out / "changes.txt", changes);
}

}  // namespace grader
