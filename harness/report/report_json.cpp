#include "report_json.hpp"

#include "files/strict_json.hpp"
#include "files/text_files.hpp"
#include "files/whole_file.hpp"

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
            if (t.speed_ratio)
                tests.back()["speed_ratio"] = *t.speed_ratio;
        }
        exercises.push_back({{"name", e.name},
                             {"title", e.title},
                             {"score", e.score},
                             {"max_score", e.max_score},
                             {"status", to_string(e.status)},
                             {"message", e.message},
                             {"build",
                              {{"seconds", e.build_seconds},
                               {"from_cache", e.built_from_cache},
                               {"objects_from_cache", e.objects_from_cache},
                               {"reference_dependencies", e.reference_dependencies},
                               {"notes", e.notes},
                               {"diagnostics", diagnostics_json(e.diagnostics)},
                               {"log", e.build_log}}},
                             {"run", {{"seconds", e.run_seconds}, {"starts", e.program_starts}, {"output", e.program_output}}},
                             {"tests", tests},
                             {"input_key", e.input_key},
                             {"kept", e.kept},
                             {"kept_from_the_class", e.kept_from_the_class}});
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

namespace {

RenderOutcome render_from(const StrictJson& j)
{
    RenderOutcome render;
    ImageComparison& c = render.comparison;
    c.identical = j.get<bool>("identical");
    c.score = j.get<double>("score");
    c.failing_fraction = j.get<double>("failing_fraction");
    c.failing_pixels = j.get<int>("failing_pixels");
    c.largest_blob = j.get<int>("largest_blob");
    c.mean_error = j.get<double>("mean_error");
    c.rms_error = j.get<double>("rms_error");
    c.max_error = j.get<int>("max_error");
    std::vector<int> const worst = j.get<std::vector<int>>("worst_pixel");
    if (worst.size() != 2)
        j["worst_pixel"].fail("expected [x, y]");
    c.worst_pixel = {worst[0], worst[1]};
    StrictJson const images = j["images"];
    render.student_path = images.get<std::string>("student");
    render.reference_path = images.get<std::string>("reference");
    render.difference_path = images.get<std::string>("difference");
    return render;
}

Visibility visibility_from(const StrictJson& j)
{
    std::string const name = j.as<std::string>();
    for (Visibility v : {Visibility::visible, Visibility::hidden, Visibility::after_due_date, Visibility::after_published})
        if (name == to_string(v))
            return v;
    j.fail("\"" + name + "\" is not a visibility");
}

TestResult test_from(const StrictJson& j)
{
    TestResult t;
    t.name = j.get<std::string>("name");
    t.score = j.get<double>("score");
    t.max_score = j.get<double>("max_score");
    std::optional<Status> const status = status_named(j.get<std::string>("status"));
    if (!status)
        j["status"].fail("\"" + j.get<std::string>("status") + "\" is not a test's status");
    t.status = *status;
    t.output = j.get<std::string>("output");
    t.visibility = visibility_from(j["visibility"]);
    t.seconds = j.get<double>("seconds");
    if (j.has("render"))
        t.render = render_from(j["render"]);
    if (j.has("speed_ratio"))
        t.speed_ratio = j.get<double>("speed_ratio");
    return t;
}

ExerciseResult exercise_from(const StrictJson& j)
{
    ExerciseResult e;
    e.name = j.get<std::string>("name");
    e.title = j.get<std::string>("title");
    e.score = j.get<double>("score");
    e.max_score = j.get<double>("max_score");
    std::optional<ExerciseStatus> const status = exercise_status_named(j.get<std::string>("status"));
    if (!status)
        j["status"].fail("\"" + j.get<std::string>("status") + "\" is not an exercise's status");
    e.status = *status;
    e.message = j.get<std::string>("message");
    StrictJson const build = j["build"];
    e.build_seconds = build.get<double>("seconds");
    if (build.has("from_cache"))
        e.built_from_cache = build.get<bool>("from_cache");
    if (build.has("objects_from_cache"))
        e.objects_from_cache = build.get<std::vector<std::string>>("objects_from_cache");
    e.reference_dependencies = build.get<std::vector<std::string>>("reference_dependencies");
    e.notes = build.get<std::vector<std::string>>("notes");
    for (StrictJson const& d : build.elements("diagnostics"))
        e.diagnostics.push_back({d.get<std::string>("file"), d.get<int>("line"), d.get<int>("column"),
                                 d.get<std::string>("severity"), d.get<std::string>("message")});
    e.build_log = build.get<std::string>("log");
    StrictJson const run = j["run"];
    e.run_seconds = run.get<double>("seconds");
    e.program_starts = run.get<int>("starts");
    e.program_output = run.get<std::string>("output");
    for (StrictJson const& t : j.elements("tests"))
        e.tests.push_back(test_from(t));
    if (j.has("input_key"))  // a report of an earlier grader has none: nothing of it is kept
        e.input_key = j.get<std::string>("input_key");
    if (j.has("kept"))
        e.kept = j.get<bool>("kept");
    if (j.has("kept_from_the_class"))
        e.kept_from_the_class = j.get<bool>("kept_from_the_class");
    if (j.has("graphics")) {
        StrictJson const g = j["graphics"];
        e.graphics = GraphicsContext{g.get<std::string>("backend"), g.get<std::string>("renderer"), g.get<std::string>("version")};
    }
    return e;
}

}  // namespace

Report report_from_json(const nlohmann::json& j, const std::string& file)
{
    StrictJson const r(j, file);
    Report report;
    report.score = r.get<double>("score");
    report.max_score = r.get<double>("max_score");
    report.execution_time = r.get<double>("execution_time");
    report.source = r.get<std::string>("source");
    report.rubric = r.get<std::string>("rubric");
    report.isolation = r.get<std::string>("isolation");
    report.notes = r.get<std::vector<std::string>>("notes");
    report.seed = r.get<std::string>("seed");
    for (StrictJson const& e : r.elements("exercises"))
        report.exercises.push_back(exercise_from(e));
    return report;
}

std::optional<Report> read_report(const std::filesystem::path& path)
{
    std::optional<std::string> const text = read_whole_file(path);
    if (!text)
        return std::nullopt;
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(*text);
    } catch (nlohmann::json::exception const& e) {
        throw JsonShapeError(path.string() + ": not JSON: " + e.what());
    }
    return report_from_json(j, path.string());
}

void write_report(const Report& report, const std::filesystem::path& path)
{
    write_text(path, json_report(report).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace grader
