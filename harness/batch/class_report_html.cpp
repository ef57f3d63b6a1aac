#include "class_report_html.hpp"

#include "batch/student_problems.hpp"
#include "files/text_files.hpp"
#include "report/page_template.hpp"
#include "report/report_page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace grader {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr int histogram_bins = 11;  // 0-9 %, ..., 90-99 %, and full marks alone

// Each bar a tenth of the marks, and full marks a bar of their own: "90-100 %" would hide who
// lost a point among those who lost none.
json histogram(const std::vector<double>& fractions)
{
    std::vector<int> bins(histogram_bins, 0);
    for (double f : fractions)
        ++bins[f >= 1 ? histogram_bins - 1 : std::min(histogram_bins - 2, int(std::max(f, 0.0) * 10))];
    int const tallest = std::max(1, *std::max_element(bins.begin(), bins.end()));
    int const width = 40, height = 120;
    json bars = json::array();
    for (int b = 0; b < histogram_bins; ++b) {
        bool const full = b == histogram_bins - 1;
        int const h = bins[b] * height / tallest;
        bars.push_back({{"x", 10 + b * width}, {"y", 10 + height - h}, {"width", width - 4}, {"height", h},
                        {"range", full ? std::string("100 %") : fmt::format("{}-{} %", b * 10, b * 10 + 9)},
                        {"count", std::to_string(bins[b])}, {"middle", 10 + b * width + 18}, {"count_y", height + 24},
                        {"label_y", height + 37}, {"label", fmt::format("{}%", b * 10)}});
    }
    return {{"width", width * histogram_bins + 20}, {"height", height + 40}, {"bars", bars}};
}

json student_view(const StudentOutcome& s, const fs::path& folder)
{
    json view = {{"class_page", true}, {"failed", s.failed}, {"error", s.error}};
    if (s.failed || !s.report)
        return view;
    json taken = json::array();
    for (TakenFile const& f : s.taken.files)
        taken.push_back({{"file", f.file}, {"from", f.from != f.file && f.from != s.taken.root + "/" + f.file ? f.from : ""}});
    json changes = json::array();
    for (ScoreChange const& c : s.changes)
        changes.push_back(describe(c));
    std::size_t const ignored = s.taken.ignored.size();
    view.update(report_view(*s.report, folder));
    view.update({{"state", s.state}, {"from", s.source.path.filename().string()}, {"root", s.taken.root}, {"taken", taken},
                 {"has_missing", !s.taken.missing.empty()}, {"missing", s.taken.missing},
                 {"has_passed_over", !s.taken.passed_over.empty()}, {"passed_over", s.taken.passed_over},
                 {"ignored", ignored ? fmt::format("{} other file{} ignored", ignored, ignored == 1 ? "" : "s") : ""},
                 {"problem", s.taken.problem}, {"has_changes", !changes.empty()}, {"changes", changes}});
    return view;
}

}  // namespace

void write_class_report(const BatchResult& batch, const Rubric& rubric, const fs::path& out, const ClassPages& pages)
{
    std::vector<double> fractions;
    std::map<std::pair<std::string, std::string>, std::pair<int, int>> passes;  // (passed, graded)
    for (StudentOutcome const& s : batch.students) {
        fs::path const folder = out / "students" / s.source.student;
        write_text(folder / "index.html", render_page(s.source.student, student_page_template(), student_view(s, folder)));
        if (!s.report || not_graded(s))  // nothing of it graded: out of the histogram and the pass rates
            continue;
        double const max_score = s.report->max_score;
        fractions.push_back(max_score > 0 ? s.report->score / max_score : 0);
        for (ExerciseResult const& e : s.report->exercises)
            for (TestResult const& t : e.tests) {
                auto& [passed, graded] = passes[{e.name, t.name}];
                ++graded;
                passed += t.max_score > 0 && t.score >= t.max_score;
            }
    }

    std::vector<double> sorted = fractions;
    std::sort(sorted.begin(), sorted.end());
    double const mean = sorted.empty() ? 0 : std::accumulate(sorted.begin(), sorted.end(), 0.0) / sorted.size();
    double const median = sorted.empty() ? 0 : sorted[sorted.size() / 2];
    std::size_t const failed = std::count_if(batch.students.begin(), batch.students.end(), [](auto& s) { return not_graded(s); });

    // the columns of the exercises graded (a batch with --exercise grades some only)
    std::vector<const RubricExercise*> columns;
    json column_names = json::array();
    for (RubricExercise const& e : rubric.exercises)
        if (std::any_of(passes.begin(), passes.end(), [&](auto const& p) { return p.first.first == e.name; })) {
            columns.push_back(&e);
            column_names.push_back(e.name);
        }
    json students = json::array();
    for (StudentOutcome const& s : batch.students) {
        std::vector<StudentProblem> const problems = problems_of(s);
        std::string kinds, places, lost;  // for the table's filters: "kind|...", "kind@exercise|...", "exercise ..."
        for (StudentProblem const& p : problems) {
            kinds += (kinds.empty() ? "" : "|") + p.kind;
            for (std::string const& e : p.exercises)
                places += (places.empty() ? "" : "|") + p.kind + "@" + e;
        }
        if (s.report)
            for (ExerciseResult const& e : s.report->exercises)
                if (e.score < e.max_score)
                    lost += (lost.empty() ? "" : " ") + e.name;
        json row = {{"name", s.source.student}, {"failed", !s.report || not_graded(s)},
                    {"error", s.failed ? s.error : s.taken.problem}, {"span", columns.size() + 2},
                    {"problems", problems_text(problems)}, {"kinds", kinds}, {"places", places}, {"lost", lost}};
        if (s.report) {
            row["total"] = score_cell(s.report->score, s.report->max_score);
            row["exercises"] = json::array();
            for (RubricExercise const* e : columns) {
                auto const& exercises = s.report->exercises;
                auto const it = std::find_if(exercises.begin(), exercises.end(), [&](auto& r) { return r.name == e->name; });
                json cell = it == exercises.end() ? json::object() : score_cell(it->score, it->max_score);
                cell["graded"] = it != exercises.end();
                row["exercises"].push_back(cell);
            }
            row["state"] = s.state + (s.taken.missing.empty() ? "" : fmt::format(", {} missing", s.taken.missing.size()));
        }
        students.push_back(row);
    }
    json tests = json::array();
    for (RubricExercise const& e : rubric.exercises)
        for (RubricTest const& t : e.tests) {
            auto const it = passes.find({e.name, t.name});
            if (it == passes.end())
                continue;
            auto const [passed, graded] = it->second;
            double const rate = graded ? double(passed) / graded : 0;
            tests.push_back({{"exercise", e.name}, {"test", t.name}, {"points", t.points}, {"passed", std::to_string(passed)},
                             {"graded", std::to_string(graded)}, {"bar_width", std::lround(200 * rate)},
                             {"percent", std::to_string(std::lround(100 * rate))}});
        }
    json const view = {{"graded", std::to_string(fractions.size())}, {"rubric", rubric.path.string()},
                       {"not_graded", failed ? std::to_string(failed) : ""},
                       {"mean_percent", std::to_string(std::lround(100 * mean))},
                       {"median_percent", std::to_string(std::lround(100 * median))},
                       {"histogram", histogram(fractions)}, {"columns", column_names}, {"students", students},
                       {"problem_kinds", problem_kinds()}, {"similarity", pages.similarity},
                       {"similarity_page", !pages.similarity.empty() && fs::exists(out / "similarity.html")},
                       {"speed_charts", pages.speed_charts ? fmt::format("{} speed test{}", pages.speed_charts,
                                                                         pages.speed_charts == 1 ? "" : "s") : ""},
                       {"tests", tests}};
    std::string const title = (rubric.course.empty() ? std::string("The class") : rubric.course + ": the class");
    write_text(out / "index.html", render_page(title, class_report_template(), view));
}

}  // namespace grader
