// scanline's own tests: its seeded test, its cases as data, and its speed test's points for the
// reference's code, a slow variant, a fill over the whole canvas, and a submission whose own
// bresenham.cpp or barycentric.cpp does not build.
#include "support/exercise_tests.hpp"
#include "support/grader_fixture.hpp"
#include "rubric/rubric.hpp"
#include "exercises/scanline/scanline_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::scanline::tests(), "table_basic").cases, [](auto const& c) {
        auto const& t = c.triangles.front();
        return fmt::format("p0 == {} && p1 == {} && p2 == {}", cpp(t.v0.pixel), cpp(t.v1.pixel), cpp(t.v2.pixel));
    });
}

INSTANTIATE_TEST_SUITE_P(scanline, SeededTest,
                         ::testing::Values(Seeded{.exercise = "scanline",
                                                  .test = "table_basic",
                                                  .function = "std::vector<Span> scanline_table(",
                                                  .stub_answer = "{}",
                                                  .drawn = 2,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(scanline, PublicCases,
                         ::testing::Values(CaseList{.exercise = "scanline",
                                                    .tests = [] { return nlohmann::json(cases::scanline::tests()); },
                                                    .canvas = {cases::scanline::canvas_width, cases::scanline::canvas_height},
                                                    .exempt = {"speed"}}));  // its triangles are drawn as it runs

// The speed test alone (grader.json's scanline.speed, in a rubric of its own), graded several
// times: the reference's code full marks every time (ratio about 1), the calibration's slow
// variant (every triangle rasterized five times) some of the points and not all, and a fill that
// visits the whole canvas for every triangle none. The student's program is timed with the
// student's own bresenham.cpp and barycentric.cpp (here the solutions' copies): the message says
// so. The ratios sit far from the bounds (2 and 6), and CPU time does not grow with the machine's
// load: these hold beside busy loops and under ctest -j 2.
TEST(ScanlineSpeed, TheSpeedTestGivesTheReferenceAllASlowVariantSomeAWholeCanvasFillNone)
{
    fs::path const rubric = rubric_of_one_test("scanline", "speed");
    fs::path const slow = calibration_variant("scanline", "slow", "every_triangle_rasterized_five_times");
    fs::path const whole_canvas = calibration_variant("scanline", "known_wrong", "fill_visits_the_whole_canvas_per_triangle");
    auto const speed_test = [&](const fs::path& source) { return graded_alone(source, "scanline", "speed", rubric); };

    for (int run = 0; run < 3; ++run) {
        nlohmann::json const t = speed_test(repository() / "solutions");
        EXPECT_EQ(t["score"], 2.0) << t["output"];
        EXPECT_EQ(t["status"], "passed") << t["output"];
        EXPECT_NE(timed_rounds(t["output"]), TimedRounds::other)
            << "right answers: every block timed, or full marks to spare after 8\n" << t["output"];
        EXPECT_NE(t["output"].get<std::string>().find("with your own bresenham() and barycentric()"), std::string::npos)
            << t["output"];
    }
    for (int run = 0; run < 2; ++run) {
        nlohmann::json const t = speed_test(slow);
        EXPECT_EQ(timed_rounds(t["output"]), TimedRounds::all) << "between the bounds: every block timed\n" << t["output"];
        EXPECT_GT(t["score"].get<double>(), 0.0) << t["output"];
        EXPECT_LT(t["score"].get<double>(), 2.0) << t["output"];
        EXPECT_NE(t["output"].get<std::string>().find("The reference walks each span of the table once"), std::string::npos)
            << t["output"];
    }
    for (int run = 0; run < 2; ++run) {
        nlohmann::json const t = speed_test(whole_canvas);
        EXPECT_EQ(t["score"], 0.0) << t["output"];
        std::string const output = t["output"];
        // stopped at its block's 1 s, or hopeless after three rounds: either way no points, and why
        if (t["status"] == "timeout") {
            for (char const* said : {"more than 1 s of CPU time", "The block was rasterize() of 256 triangles",
                                     "with your own bresenham() and barycentric()", "every pixel of the canvas"})
                EXPECT_NE(output.find(said), std::string::npos) << said << "\n" << output;
        } else {
            EXPECT_EQ(t["status"], "failed") << output;
            EXPECT_NE(output.find("The reference walks each span of the table once"), std::string::npos) << output;
        }
    }
    for (fs::path const& made : {rubric.parent_path(), slow, whole_canvas})
        fs::remove_all(made);
}

// The speed test links the student's scanline.cpp with the student's own bresenham.cpp and
// barycentric.cpp: one missing, or one that does not compile, scores the speed test 0 with a
// message that names it, and costs nothing else (the other tests call the references).
TEST(ScanlineSpeed, AnOwnPrerequisiteThatDoesNotBuildCostsTheSpeedTestOnly)
{
    double const all = load_rubric(repository() / "grader.json").find("scanline")->max_score();
    double const speed_points = 2;
    fs::path const missing = copy_of_solutions();
    fs::remove(missing / "bresenham.cpp");
    fs::path const broken = copy_of_solutions();
    write_file(broken / "barycentric.cpp", read_file(broken / "barycentric.cpp") + "\nint broken = ;\n");
    for (auto const& [source, said] : {std::pair{missing, std::string("bresenham.cpp not found (scanline needs it)")}, std::pair{broken, std::string("barycentric.cpp does not compile")}}) {
        GraderRun const run = grade(source, {"scanline"});
        EXPECT_EQ(run.exit_code, 0) << run.output;
        nlohmann::json const& exercise = exercise_of(run.report, "scanline");
        EXPECT_EQ(exercise["score"].get<double>(), all - speed_points) << run.output;
        nlohmann::json const& t = test_of(run.report, "scanline", "speed");
        EXPECT_EQ(t["score"], 0.0) << t["output"];
        std::string const output = t["output"];
        for (std::string const& part : {said, std::string("the speed test times your scanline.cpp with your own "
                                                          "bresenham.cpp and barycentric.cpp")})
            EXPECT_NE(output.find(part), std::string::npos) << part << "\n" << output;
    }
    for (fs::path const& made : {missing, broken})
        fs::remove_all(made);
}

}  // namespace
}  // namespace grader::testing
