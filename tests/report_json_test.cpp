// The report read back is the report written (report/report_json.hpp), and a report that is not
// one says which file and which key: a renamed or missing key is never read as 0.
#include "batch/student_outcome_json.hpp"
#include "report/report_json.hpp"

#include <gtest/gtest.h>

namespace grader {
namespace {

Report a_full_report()
{
    Report report;
    report.source = "alice/";
    report.rubric = "grader.json";
    report.isolation = "bubblewrap";
    report.notes = {"took exercises/bresenham.cpp from src/"};
    report.seed = "alice";
    report.score = 3.5;
    report.max_score = 10;
    report.execution_time = 12.25;
    ExerciseResult e;
    e.name = "phong";
    e.title = "Phong shading";
    e.score = 3.5;
    e.max_score = 10;
    e.status = ExerciseStatus::compile_error;
    e.message = "does not compile";
    e.diagnostics = {{"phong.glsl", 12, 4, "error", "'vec5' : undeclared"}};
    e.build_log = "0:12(4): error";
    e.reference_dependencies = {"bresenham"};
    e.notes = {"a note"};
    e.program_output = "printed";
    e.program_starts = 2;
    e.build_seconds = 1.5;
    e.run_seconds = 2.5;
    e.graphics = GraphicsContext{"EGL surfaceless", "llvmpipe", "4.5"};
    TestResult t{"specular", 1.5, 4, Status::failed, "expected 1, got 2", Visibility::after_due_date, 0.75, std::nullopt};
    RenderOutcome render;
    render.comparison.identical = false;
    render.comparison.score = 0.5;
    render.comparison.failing_pixels = 12;
    render.comparison.failing_fraction = 0.25;
    render.comparison.largest_blob = 7;
    render.comparison.mean_error = 3.5;
    render.comparison.rms_error = 4.5;
    render.comparison.max_error = 200;
    render.comparison.worst_pixel = {3, 9};
    render.student_path = "images/phong/specular.student.png";
    render.reference_path = "images/phong/specular.reference.png";
    render.difference_path = "images/phong/specular.difference.png";
    t.render = render;
    e.tests = {t, {"ambient", 2, 6, Status::passed, "", Visibility::visible, 0.5, std::nullopt}};
    e.tests.push_back({"speed", 1, 2, Status::passed, "ratio 2.75", Visibility::visible, 0.25, std::nullopt, 2.75});
    report.exercises = {e};
    return report;
}

nlohmann::json written(const Report& report) { return nlohmann::json::parse(json_report(report).dump()); }

std::string error_reading(const nlohmann::json& j)
{
    try {
        report_from_json(j, "students/alice/report.json");
    } catch (JsonShapeError const& e) {
        return e.what();
    }
    return "";
}

TEST(ReportJson, ReadsBackWhatItWrote)
{
    Report const report = a_full_report();
    Report const read = report_from_json(written(report), "report.json");
    EXPECT_EQ(json_report(read), json_report(report));
    ASSERT_EQ(read.exercises.size(), 1u);
    ExerciseResult const& e = read.exercises[0];
    EXPECT_EQ(e.status, ExerciseStatus::compile_error);
    ASSERT_EQ(e.tests.size(), 3u);
    EXPECT_FALSE(e.tests[0].speed_ratio);
    EXPECT_EQ(e.tests[2].speed_ratio, 2.75);
    EXPECT_EQ(e.tests[0].status, Status::failed);
    EXPECT_EQ(e.tests[0].visibility, Visibility::after_due_date);
    ASSERT_TRUE(e.tests[0].render);
    EXPECT_EQ(e.tests[0].render->comparison.worst_pixel, glm::ivec2(3, 9));
    EXPECT_FALSE(e.tests[1].render);
    ASSERT_TRUE(e.graphics);
    EXPECT_EQ(e.graphics->renderer, "llvmpipe");
}

TEST(ReportJson, AMissingKeyNamesTheFileAndTheKey)
{
    nlohmann::json j = written(a_full_report());
    j["exercises"][0]["tests"][1].erase("score");
    EXPECT_EQ(error_reading(j), "students/alice/report.json: exercises[0].tests[1].score: missing");
    j = written(a_full_report());
    j.erase("max_score");
    EXPECT_EQ(error_reading(j), "students/alice/report.json: max_score: missing");
    j = written(a_full_report());
    j["exercises"][0]["build"].erase("diagnostics");
    EXPECT_EQ(error_reading(j), "students/alice/report.json: exercises[0].build.diagnostics: missing");
}

TEST(ReportJson, AValueOfAnotherTypeOrAnUnknownStatusIsAnError)
{
    nlohmann::json j = written(a_full_report());
    j["exercises"][0]["score"] = "3.5";
    EXPECT_EQ(error_reading(j), "students/alice/report.json: exercises[0].score: expected a number, found string");
    j = written(a_full_report());
    j["exercises"][0]["status"] = "compiled";
    EXPECT_NE(error_reading(j).find("exercises[0].status: \"compiled\" is not an exercise's status"), std::string::npos);
    j = written(a_full_report());
    j["exercises"][0]["tests"][0]["status"] = "PASSED";
    EXPECT_NE(error_reading(j).find("exercises[0].tests[0].status"), std::string::npos);
    j = written(a_full_report());
    j["exercises"] = nlohmann::json::array({"phong"});
    EXPECT_NE(error_reading(j).find("exercises[0]: expected an object"), std::string::npos) << error_reading(j);
    EXPECT_NE(error_reading(nlohmann::json::array()).find("expected an object"), std::string::npos);
}

TEST(StudentOutcomeJson, ReadsBackWhatItWrote)
{
    StudentOutcome s;
    s.source.student = "bob";
    s.source.path = "class/bob.zip";
    s.state = "submission changed";
    s.failed = true;
    s.error = "its grader failed";
    s.seconds = 4.5;
    s.taken.root = "bob-main";
    s.taken.files = {{"exercises/phong.glsl", "bob-main/phong.glsl"}};
    s.taken.missing = {"exercises/normals.cpp"};
    s.taken.ignored = {"notes.txt"};
    s.taken.problem = "two copies of phong.glsl";
    s.changes = {{"phong", "specular", 1, 2, "now passed, was failed"}};
    nlohmann::json const j = nlohmann::json::parse(student_outcome_json(s).dump());
    StudentOutcome const read = student_outcome_from(StrictJson(j, "summary.json", "students[0]"));
    EXPECT_EQ(student_outcome_json(read), student_outcome_json(s));
    nlohmann::json broken = j;
    broken.erase("failed");
    try {
        student_outcome_from(StrictJson(broken, "summary.json", "students[0]"));
        ADD_FAILURE() << "a summary without `failed` was read";
    } catch (JsonShapeError const& e) {
        EXPECT_STREQ(e.what(), "summary.json: students[0].failed: missing");
    }
}

}  // namespace
}  // namespace grader
