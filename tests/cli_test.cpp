// The command line: help, usage errors and configuration errors give a message and exit 2;
// grading exits 0 whatever the score.
#include "support/grader_fixture.hpp"

#include "rubric/rubric.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace grader::testing {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(Cli, HelpExitsZero)
{
    GraderRun const run = run_grader({"grade", "--help"});
    EXPECT_EQ(run.exit_code, 0);
    EXPECT_TRUE(contains(run.output, "--source")) << run.output;
    EXPECT_TRUE(contains(run.output, "--gradescope")) << run.output;
}

TEST(Cli, EachCommandsHelpEndsWithItsOwnExamples)
{
    for (std::string const command : {"grade", "batch", "merge", "gradescope-package", "release", "references", "chart", "list"}) {
        GraderRun const run = run_grader({command, "--help"});
        EXPECT_EQ(run.exit_code, 0) << command;
        std::size_t const examples = run.output.rfind("Examples:\n");
        ASSERT_NE(examples, std::string::npos) << run.output;
        std::string const tail = run.output.substr(examples);
        EXPECT_TRUE(contains(tail, "  grader " + command)) << tail;
        EXPECT_FALSE(contains(tail, "grader view phong")) << command << ": the examples of every command, not its own";
        EXPECT_TRUE(contains(tail, "Exit status: 0")) << tail;
    }
}

TEST(Cli, GradingExitsZeroWhateverTheScore)
{
    GraderRun const run = run_grader({"grade", "--exercise", "bresenham"});
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_EQ(run.report["score"], 0);
    EXPECT_TRUE(contains(run.output, "bresenham")) << run.output;
    EXPECT_FALSE(contains(run.output, "\x1b[")) << "no colour when the output is not a terminal";
}

TEST(Cli, SummaryIsALinePerExercise)
{
    GraderRun const run = run_grader({"grade", "--exercise", "bresenham", "--exercise", "matrices", "--summary"});
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_TRUE(contains(run.output, "\nbresenham        0/22 0 of 8 tests passed\nmatrices         0/25 ")) << run.output;
    EXPECT_FALSE(contains(run.output, "failed ")) << "no test's lines:\n" << run.output;
    EXPECT_EQ(run_grader({"grade", "--summary", "-v"}).exit_code, 2) << "one or the other";
}

TEST(Cli, AnUnknownExerciseIsAUsageError)
{
    GraderRun const run = run_grader({"grade", "--exercise", "phong_shading"});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_TRUE(contains(run.output, "--exercise phong_shading: not in")) << run.output;
    EXPECT_TRUE(run.report.is_null());
}

TEST(Cli, AMistypedNameSaysWhichItProbablyMeant)
{
    struct Mistake {
        std::vector<std::string> arguments;
        std::string said;
    };
    for (Mistake const& m : {Mistake{{"grad"}, "grader: grad: not a command (did you mean grade?); the commands are grade,"},
                             Mistake{{"gradescope"}, "(did you mean gradescope-package?)"},
                             Mistake{{"grade", "--exercise", "bresenhm"}, "not in"},
                             Mistake{{"grade", "--exercise", "bresenhm"}, "(did you mean bresenham?); it has barycentric,"},
                             Mistake{{"batch", "/tmp", "--out", "/nonexistent/out", "--exercise", "uvgrid"},
                                     "(did you mean uv_grid?)"},
                             Mistake{{"chart", "--family", "shadin"}, "(did you mean shading?); the families are"}}) {
        GraderRun const run = run_grader(m.arguments);
        EXPECT_EQ(run.exit_code, 2) << m.arguments[0];
        EXPECT_TRUE(contains(run.output, m.said)) << run.output;
    }
    GraderRun const far = run_grader({"frobnicate"});
    EXPECT_EQ(far.exit_code, 2);
    EXPECT_TRUE(contains(far.output, "frobnicate: not a command; the commands are")) << far.output;
    EXPECT_FALSE(contains(far.output, "did you mean")) << "no guess when no name is close";
}

TEST(Cli, AMissingSourceFolderIsAUsageError)
{
    GraderRun const run = run_grader({"grade", "--source", "/nonexistent/submission"});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_TRUE(contains(run.output, "/nonexistent/submission: not a folder")) << run.output;
}

TEST(Cli, AFolderWithNoFileOfAnExerciseIsAUsageErrorOfOneLine)
{
    fs::path const folder = fs::temp_directory_path() / ("no-exercise-" + std::to_string(::getpid()));
    fs::create_directories(folder / "shaders");
    write_file(folder / "notes.txt", "not an exercise\n");
    GraderRun const run = run_grader({"grade", "--source", folder.string(), "--out", ""});
    GraderRun const phong = run_grader({"grade", "--source", folder.string(), "--exercise", "phong", "--out", ""});
    write_file(folder / "matrices.cpp", "// begun\n");
    GraderRun const begun = run_grader({"grade", "--source", folder.string(), "--out", ""});
    fs::remove_all(folder);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_TRUE(contains(run.output, "none of the files graded is there (barycentric.cpp, bresenham.cpp,")) << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
    EXPECT_EQ(phong.exit_code, 2);
    EXPECT_TRUE(contains(phong.output, "none of the files graded is there (shaders/phong.glsl)")) << phong.output;
    EXPECT_EQ(begun.exit_code, 0) << "one file of an exercise: graded, the others are missing" << begun.output;
}

TEST(Cli, AnUnreadableArchiveIsNamedOnce)
{
    fs::path const folder = fs::temp_directory_path() / ("unreadable-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    write_file(folder / "judy.zip", "not an archive\n");
    GraderRun const run = run_grader({"grade", "--submission", (folder / "judy.zip").string(), "--exercise", "barycentric",
                                      "--out", (folder / "out").string()});
    fs::remove_all(folder);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_TRUE(contains(run.output, "judy.zip: cannot be read as an archive")) << run.output;
    EXPECT_FALSE(contains(run.output, "judy.zip: judy.zip")) << run.output;
}

TEST(Cli, AMalformedRubricIsAConfigurationErrorNamingTheKey)
{
    fs::path const rubric = fs::temp_directory_path() / ("rubric-" + std::to_string(::getpid()) + ".json");
    write_file(rubric, R"({"exercises": {"bresenham": {"tests": {"single_pixel": {"points": "two"}}}}})");
    GraderRun const run = run_grader({"grade", "--rubric", rubric.string()});
    fs::remove(rubric);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_TRUE(contains(run.output, "exercises.bresenham.tests.single_pixel.points: expected a number")) << run.output;
}

TEST(Cli, ListShowsTheRubric)
{
    GraderRun const run = run_grader({"list"});
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_TRUE(contains(run.output, "barycentric (25 points")) << run.output;
    EXPECT_TRUE(contains(run.output, "phong (34 points")) << run.output;
    double const total = load_rubric(repository() / "grader.json").max_score();
    EXPECT_TRUE(contains(run.output, fmt::format("total {:g} points", total))) << run.output;
}

TEST(Cli, NoCommandIsAUsageError)
{
    GraderRun const run = run_grader({});
    EXPECT_EQ(run.exit_code, 2) << run.output;
}

}  // namespace
}  // namespace grader::testing
