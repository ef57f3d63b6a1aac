#include "reports.hpp"

namespace grader {

namespace {

using ojson = nlohmann::ordered_json;

ojson render_json(const RenderOutcome& render)
{
    ImageComparison const& c = render.comparison;
    return {{"identical", c.identical},
            {"score", c.score},
            {"failing_fraction", c.failing_fraction},
            {"failing_pixels", c.failing_pixels},
            {"largest_blob", c.largest_blob},
            {"mean_error", c.mean_error},
            {"rms_error", c.rms_error},
            {"max_error", c.max_error},
            {"worst_pixel", {c.worst_pixel.x, c.worst_pixel.y}},
            {"images",
             {{"student", render.student_path}, {"reference", render.reference_path}, {"difference", render.difference_path}}}};
}

ojson diagnostics_json(const std::vector<Diagnostic>& diagnostics)
{
    ojson list = ojson::array();
    for (Diagnostic const& d : diagnostics)
        list.push_back({{"file", d.file}, {"line", d.line}, {"column", d.column}, {"severity", d.severity},
                        {"message", d.message}});
    return list;
}

}  // namespace

ojson json_report(const Report& report)
{
    ojson exercises = ojson::array();
    for (ExerciseResult const& e : report.exercises) {
        ojson tests = ojson::array();
        for (TestResult const& t : e.tests) {
            tests.push_back({{"name", t.name}, {"score", t.score}, {"max_score", t.max_score},
                             {"status", to_string(t.status)}, {"output", t.output},
                             {"visibility", to_string(t.visibility)}, {"seconds", t.seconds}});
            if (t.render)
                tests.back()["render"] = render_json(*t.render);
        }
        exercises.push_back({{"name", e.name},
                             {"title", e.title},
                             {"score", e.score},
                             {"max_score", e.max_score},
                             {"status", e.status},
                             {"message", e.message},
                             {"build",
                              {{"seconds", e.build_seconds},
                               {"reference_dependencies", e.reference_dependencies},
                               {"notes", e.notes},
                               {"diagnostics", diagnostics_json(e.diagnostics)},
                               {"log", e.build_log}}},
                             {"run", {{"seconds", e.run_seconds}, {"starts", e.program_starts}, {"output", e.program_output}}},
                             {"tests", tests}});
        if (e.graphics)
            exercises.back()["graphics"] = {
                {"backend", e.graphics->backend}, {"renderer", e.graphics->renderer}, {"version", e.graphics->version}};
    }
    return {{"score", report.score},
            {"max_score", report.max_score},
            {"execution_time", report.execution_time},
            {"source", report.source},
            {"rubric", report.rubric},
            {"isolation", report.isolation},
            {"notes", report.notes},
            {"seed", report.seed},
            {"exercises", exercises}};
}

}  // namespace grader
