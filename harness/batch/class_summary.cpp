#include "class_summary.hpp"

#include "batch/content_key.hpp"
#include "files/text_files.hpp"

#include <fmt/format.h>

#include <fstream>

namespace grader {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

// The score the report gives a test, or of an exercise (test empty); 0 when absent.
double score_in(const nlohmann::json& report, const std::string& exercise, const std::string& test = "")
{
    if (report.is_null())
        return 0;
    for (auto const& e : report.value("exercises", nlohmann::json::array())) {
        if (e.value("name", "") != exercise)
            continue;
        if (test.empty())
            return e.value("score", 0.0);
        for (auto const& t : e.value("tests", nlohmann::json::array()))
            if (t.value("name", "") == test)
                return t.value("score", 0.0);
    }
    return 0;
}

std::string csv_field(const std::string& text)
{
    if (text.find_first_of(",\"\n") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (char c : text)
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::vector<const RubricExercise*> graded(const BatchResult& batch, const Rubric& rubric)
{
    std::vector<const RubricExercise*> exercises;
    for (RubricExercise const& e : rubric.exercises)
        for (StudentOutcome const& s : batch.students)
            if (!s.report.is_null()) {
                bool const in_report = std::any_of(s.report["exercises"].begin(), s.report["exercises"].end(),
                                                   [&](auto const& r) { return r.value("name", "") == e.name; });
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
        }
        ojson changes = ojson::array();
        for (ScoreChange const& c : s.changes)
            changes.push_back({{"exercise", c.exercise}, {"test", c.test}, {"before", c.before}, {"after", c.after},
                               {"why", c.why}});
        ojson taken = ojson::array();
        for (TakenFile const& f : s.taken.files)
            taken.push_back({{"file", f.file}, {"from", f.from}});
        students.push_back({{"student", s.source.student},
                            {"source", s.source.path.string()},
                            {"state", s.state},
                            {"failed", s.failed},
                            {"error", s.error},
                            {"score", s.report.is_null() ? 0.0 : s.report.value("score", 0.0)},
                            {"max_score", s.report.is_null() ? 0.0 : s.report.value("max_score", 0.0)},
                            {"seconds", s.seconds},
                            {"root", s.taken.root},
                            {"taken", taken},
                            {"missing", s.taken.missing},
                            {"ignored", s.taken.ignored},
                            {"problem", s.taken.problem},
                            {"exercises", per_exercise},
                            {"changes", changes}});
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
    std::string csv = "student,score,max_score,state";
    for (RubricExercise const* e : exercises)
        csv += "," + e->name;
    for (RubricExercise const* e : exercises)
        for (RubricTest const& t : e->tests)
            csv += "," + e->name + "." + t.name;
    csv += "\n";
    for (StudentOutcome const& s : batch.students) {
        csv += fmt::format("{},{:g},{:g},{}", csv_field(s.source.student), s.report.is_null() ? 0.0 : s.report.value("score", 0.0),
                           s.report.is_null() ? rubric.max_score() : s.report.value("max_score", 0.0),
                           csv_field(s.failed ? "failed: " + s.error : s.state));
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
