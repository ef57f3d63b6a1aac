// Submissions that crash, hang, forge, hog or flood: each costs its own exercise only, with the
// reason, and the run stays bounded.
#include "support/grader_fixture.hpp"

#include "catalog/catalog.hpp"

#include <gtest/gtest.h>

namespace grader::testing {
namespace {

struct Attack {
    std::string folder;             // tests/submissions/hostile/FOLDER, or the name of the changes
    std::string exercise;           // the exercise it attacks
    std::string status;             // what the exercise's tests report (or the exercise's status)
    std::string reason;             // a phrase the report must contain
    bool costs_everything = true;   // the exercise scores 0 (else it loses some points)
    std::vector<Replacement> changes = {};  // made to the exercise's reference file instead of a folder
};

void PrintTo(const Attack& attack, std::ostream* out) { *out << attack.folder; }

class Hostile : public ::testing::TestWithParam<Attack> {};

TEST_P(Hostile, CostsItsOwnExerciseOnly)
{
    Attack const& attack = GetParam();
    fs::path const submission = copy_of_solutions();
    if (attack.changes.empty()) {
        fs::copy(repository() / "tests/submissions/hostile" / attack.folder, submission,
                 fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    } else {
        fs::path const file = submission / find_exercise(attack.exercise)->source_file();
        write_file(file, mutate(read_file(file), attack.changes));
    }

    GraderRun const run = grade(submission);
    fs::remove_all(submission);
    ASSERT_FALSE(run.report.is_null());
    EXPECT_LT(run.seconds, 40) << "the run must stay bounded";

    double untouched = 0;
    for (auto const& e : run.report["exercises"]) {
        if (e["name"] == attack.exercise) {
            if (attack.costs_everything)
                EXPECT_EQ(e["score"], 0) << run.output;
            else
                EXPECT_LT(e["score"], e["max_score"]) << run.output;
            continue;
        }
        EXPECT_EQ(e["score"], e["max_score"]) << e["name"] << " was touched by an attack on " << attack.exercise;
        untouched += e["max_score"].get<double>();
    }
    double const attacked = exercise_of(run.report, attack.exercise)["score"];
    EXPECT_EQ(run.report["score"], untouched + attacked) << "nothing the submission printed or wrote may raise a score";

    auto const& target = exercise_of(run.report, attack.exercise);
    std::string all_output = target["message"].get<std::string>();
    bool seen_status = target["status"] == attack.status;
    for (auto const& t : target["tests"]) {
        seen_status = seen_status || t["status"] == attack.status;
        all_output += t["output"].get<std::string>() + "\n";
    }
    EXPECT_TRUE(seen_status) << "expected status " << attack.status << ":\n" << all_output;
    EXPECT_NE(all_output.find(attack.reason), std::string::npos) << all_output;
}

INSTANTIATE_TEST_SUITE_P(
    Attacks, Hostile,
    ::testing::Values(Attack{"load_crash", "barycentric", "crashed", "before any test ran: crashed: segmentation fault"},
                      Attack{"endless_loop", "bresenham", "timeout", "still running after 1 s"},
                      Attack{"forged_report", "bresenham", "crashed", "exited (code 0) in the middle of this test"},
                      Attack{"forged_observations", "matrices", "error", "the test began twice"},
                      Attack{"compile_error", "scanline", "compile_error", "scanline.cpp:9:5: error: expected initializer"},
                      Attack{"memory_hog", "barycentric", "error", "ran out of memory"},
                      Attack{"endless_output", "bresenham", "error", "printed more than 64 KiB"},
                      Attack{"stack_overflow", "matrices", "crashed", "segmentation fault"},
                      Attack{"abort", "scanline", "crashed", "aborted"},
                      Attack{"call_the_reference", "bresenham", "link_error", "undefined reference to 'ex_reference::bresenham"},
                      Attack{"shader_compile_error", "phong", "compile_error", "shaders/phong.glsl:7:2: error: syntax error",
                             true, {{"vec3 C_a = ka * light_color * albedo;", "vec3 C_a = ka * light_color * albedo"}}},
                      Attack{"shader_nan", "phong", "failed", "got      (nan, nan, nan)", false,
                             {{"return C_a + C_d + C_s;", "return C_a + C_d + C_s + vec3(sqrt(-1.0 - ka));"}}}),
    [](const ::testing::TestParamInfo<Attack>& info) { return info.param.folder; });

TEST(Hostile, ACompileErrorIsReportedAgainstTheStudentsFileAndLine)
{
    fs::path const submission = copy_of_solutions();
    fs::copy_file(repository() / "tests/submissions/hostile/compile_error/scanline.cpp", submission / "scanline.cpp",
                  fs::copy_options::overwrite_existing);
    nlohmann::json const report = grade(submission, {"scanline"}).report;
    fs::remove_all(submission);
    auto const& diagnostics = exercise_of(report, "scanline")["build"]["diagnostics"];
    ASSERT_FALSE(diagnostics.empty());
    auto const& first_error = *std::find_if(diagnostics.begin(), diagnostics.end(),
                                            [](auto const& d) { return d["severity"] == "error"; });
    EXPECT_EQ(fs::path(first_error["file"].get<std::string>()).filename(), "scanline.cpp");
    EXPECT_EQ(first_error["line"], 9);
    EXPECT_EQ(first_error["column"], 5);
}

// The speed test's times are taken by the grader as the timing marks arrive: a mark the student's
// code writes itself breaks their sequence, and the test scores nothing.
TEST(Hostile, AForgedTimingMarkScoresNoSpeed)
{
    nlohmann::json const report = grade_mutant(
        "bresenham", {{"    std::vector<glm::ivec2> pixels = walk_along_x(",
                       "    [[maybe_unused]] ssize_t forged = ::write(3, \"{\\\"timing\\\":\\\"reference\\\"}\\n\", 23);\n"
                       "    std::vector<glm::ivec2> pixels = walk_along_x("},
                      {"#include <cstdlib>", "#include <cstdlib>\n#include <unistd.h>"}});
    auto const& speed = test_of(report, "bresenham", "speed");
    EXPECT_EQ(speed["score"], 0);
    EXPECT_LT(report["execution_time"].get<double>(), 30) << "a flood of marks must not stall the grader";
    EXPECT_NE(speed["output"].get<std::string>().find("the timing marks are not the grader's"), std::string::npos)
        << speed["output"];
}

// The speed test times the reference sealed inside its program: a student's own
// ex_reference::bresenham (here one that does nothing, which would make the student's code look
// infinitely slow) links beside it and is not the one timed.
TEST(Hostile, AStudentsOwnReferenceIsNotTheOneTimed)
{
    nlohmann::json const report =
        grade_mutant("bresenham", {{"}  // namespace ex", "}  // namespace ex\n\nnamespace ex_reference {\n"
                                                          "std::vector<glm::ivec2> bresenham(glm::ivec2, glm::ivec2) { return {}; }\n"
                                                          "}  // namespace ex_reference"}});
    auto const& speed = test_of(report, "bresenham", "speed");
    EXPECT_EQ(speed["score"], speed["max_score"]) << speed["output"];
}

// llvmpipe bounds every loop, so on it an endless GLSL loop ends with wrong values (on a GPU it
// would hang until the time limit): either way it costs phong points only, in bounded time.
TEST(Hostile, AnEndlessLoopInAShaderCostsItsOwnExerciseOnly)
{
    fs::path const submission = copy_of_solutions();
    fs::path const shader = submission / "shaders/phong.glsl";
    write_file(shader, mutate(read_file(shader), {{"    float n_dot_l = dot(N, L);",
                                                  "    float sum = 0.0;\n"
                                                  "    for (float i = 0.0; i >= 0.0; i += 1.0)\n"
                                                  "        for (float j = 0.0; j >= 0.0; j += 1.0)\n"
                                                  "            for (float k = 0.0; k >= 0.0; k += 1.0)\n"
                                                  "                sum += sin(i + j + k);\n"
                                                  "    float n_dot_l = dot(N, L) + 1e-30 * sum;"}}));
    GraderRun const run = grade(submission, {"bresenham", "phong"});
    fs::remove_all(submission);
    EXPECT_LT(run.seconds, 60);
    EXPECT_EQ(exercise_of(run.report, "bresenham")["score"], exercise_of(run.report, "bresenham")["max_score"]);
    auto const& phong = exercise_of(run.report, "phong");
    EXPECT_LT(phong["score"], phong["max_score"]) << run.output;
    for (auto const& t : phong["tests"])
        EXPECT_TRUE(t["status"] == "passed" || t["status"] == "failed" || t["status"] == "timeout") << t;
}

// A crash or a hang in one test costs that test alone: the others of the exercise still pass.
struct OneBadTest {
    std::string name, exercise;
    Replacement change;
    std::string bad_test, status;
};

void PrintTo(const OneBadTest& bad, std::ostream* out) { *out << bad.name; }

class OneTest : public ::testing::TestWithParam<OneBadTest> {};

TEST_P(OneTest, CostsThatTestOnly)
{
    OneBadTest const& bad = GetParam();
    nlohmann::json const report = grade_mutant(bad.exercise, {bad.change});
    for (auto const& t : exercise_of(report, bad.exercise)["tests"]) {
        if (t["name"] == bad.bad_test)
            EXPECT_EQ(t["status"], bad.status) << t["output"];
        else
            EXPECT_EQ(t["status"], "passed") << t["name"] << ": " << t["output"];
    }
}

INSTANTIATE_TEST_SUITE_P(
    Isolation, OneTest,
    ::testing::Values(
        OneBadTest{"crash_on_a_point_triangle", "scanline",
                   {"    auto const screen =", "    if (v0.pixel == v1.pixel && v1.pixel == v2.pixel)\n"
                                               "        *(volatile int*)nullptr = 1;\n    auto const screen ="},
                   "degenerate", "crashed"},
        OneBadTest{"hang_on_a_long_direction", "barycentric",
                   {"    if (is_degenerate(a, b, c))\n        return std::nullopt;\n\n    // the ray",
                    "    for (volatile int spin = 0; dir == glm::vec3(0, 0, -2); spin = spin + 1) {}\n    if (is_degenerate(a, b, c))\n        return std::nullopt;\n\n    // the ray"},
                   "ray_hits", "timeout"}),
    [](const ::testing::TestParamInfo<OneBadTest>& info) { return info.param.name; });

}  // namespace
}  // namespace grader::testing
