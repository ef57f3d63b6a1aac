#include "report_page.hpp"

#include "files/text_files.hpp"
#include "report/page_template.hpp"

#include <algorithm>
#include <cmath>

namespace grader {

namespace fs = std::filesystem;
using json = nlohmann::json;

const RenderCaption render_captions[3] = {
    {"student", "yours"},
    {"reference", "the reference"},
    {"difference", "the difference: red fails, orange differs within tolerance"},
};

json score_cell(double score, double max_score)
{
    double const f = max_score > 0 ? std::clamp(score / max_score, 0.0, 1.0) : 0;
    return {{"score", score}, {"hue", std::lround(120 * f)}};
}

std::array<const std::string*, 3> image_paths(const RenderOutcome& render)
{
    return {&render.student_path, &render.reference_path, &render.difference_path};
}

namespace {

json test_view(const TestResult& t, bool built, const fs::path& folder)
{
    json view = score_cell(t.score, t.max_score);
    bool const passed = t.status == Status::passed;
    view.update({{"name", t.name}, {"status", built ? to_string(t.status) : "not run"},
                 {"class", passed ? "passed" : "failed"}, {"output", passed || !built ? "" : t.output},
                 {"has_images", bool(t.render)}, {"images", json::array()}});
    if (t.render) {
        auto const paths = image_paths(*t.render);
        for (int k = 0; k < 3; ++k)
            view["images"].push_back(
                {{"which", render_captions[k].which}, {"caption", render_captions[k].caption},
                 {"src", fs::absolute(*paths[k]).lexically_relative(fs::absolute(folder)).generic_string()}});
    }
    return view;
}

}  // namespace

json report_view(const Report& report, const fs::path& folder)
{
    json exercises = json::array();
    for (ExerciseResult const& e : report.exercises) {
        bool const unbuilt = did_not_build(e.status);  // its compiler's messages once, above its tests
        json tests = json::array();
        for (TestResult const& t : e.tests)
            tests.push_back(test_view(t, !unbuilt, folder));
        exercises.push_back({{"name", e.name}, {"score", e.score}, {"max_score", e.max_score},
                             {"full", e.score >= e.max_score}, {"message", e.message},
                             {"build_log", unbuilt ? e.build_log : ""}, {"tests", tests}});
    }
    return {{"score", report.score}, {"max_score", report.max_score}, {"notes", report.notes},
            {"seed", report.seed}, {"exercises", exercises}};
}

fs::path write_report_page(const Report& report, const std::string& title, const fs::path& folder)
{
    fs::path const page = folder / "index.html";
    write_text(page, render_page(title, student_page_template(), report_view(report, folder)));
    return page;
}

}  // namespace grader
