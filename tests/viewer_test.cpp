// grader view: under a virtual display (Xvfb) it opens a window and draws the renders; without
// a display it says so and exits non-zero.
#include "support/grader_fixture.hpp"

#include "images/png_files.hpp"
#include "process/process.hpp"

#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

CommandResult run_viewer(std::vector<std::string> arguments, std::vector<std::string> environment = {})
{
    SpawnOptions options;
    options.argv = std::move(arguments);
    options.environment = minimal_environment({"TMPDIR"});
    options.environment.insert(options.environment.end(), environment.begin(), environment.end());
    return run_command(options, 120, 1 << 20);
}

TEST(Viewer, DrawsTheDifferenceInAWindowUnderXvfb)
{
    fs::path const screenshot = fs::temp_directory_path() / ("view-" + std::to_string(::getpid()) + ".png");
    fs::path const submission = copy_of_solutions();
    fs::path const shader = submission / "shaders/phong.glsl";
    write_file(shader, mutate(read_file(shader), {{"vec3 u_r = 2.0 * n_dot_l * N - L;", "vec3 u_r = L - 2.0 * n_dot_l * N;"}}));
    CommandResult const r = run_viewer({"/usr/bin/xvfb-run", "-a", grader_path().string(), "view", "phong", "--source",
                                        submission.string(), "--test", "render_lights", "--show", "difference", "--size",
                                        "128", "--screenshot", screenshot.string()});
    fs::remove_all(submission);
    ASSERT_TRUE(r.succeeded()) << r.output;
    EXPECT_NE(r.output.find("% of the pixels fail"), std::string::npos) << r.output;

    Image const image = PngFiles(GRADER_TEST_PNG_MODULE).read(screenshot);
    fs::remove(screenshot);
    EXPECT_EQ(image.width, 128);
    EXPECT_EQ(image.height, 128);
    int red = 0;
    std::set<std::uint32_t> colours;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            std::uint8_t const* p = image.at(x, y);
            colours.insert(std::uint32_t(p[0]) << 16 | p[1] << 8 | p[2]);
            red += p[0] == 255 && p[1] == 32 && p[2] == 32;  // the difference image's failing pixels
        }
    EXPECT_GT(colours.size(), 3u) << "a drawn window, not a cleared one";
    EXPECT_GT(red, 100) << "the missing highlights are marked";
}

// An exercise the viewer cannot draw live (normals, in C++) is graded first, and shown from the
// grader's images: the difference of a mesh whose normals point inwards is red where it is lit.
TEST(Viewer, ShowsAnyExerciseThatRendersFromTheGradersImages)
{
    fs::path const screenshot = fs::temp_directory_path() / ("view-normals-" + std::to_string(::getpid()) + ".png");
    fs::path const submission = copy_of_solutions();
    fs::path const source = submission / "normals.cpp";
    write_file(source, mutate(read_file(source), {{"glm::vec3 const unit = glm::normalize(n);", "glm::vec3 const unit = -glm::normalize(n);"}}));
    fs::path const out = submission / "report";
    CommandResult const r = run_viewer({"/usr/bin/xvfb-run", "-a", grader_path().string(), "view", "normals", "--source",
                                        submission.string(), "--out", out.string(), "--test", "render_irregular", "--show",
                                        "difference", "--size", "128", "--screenshot", screenshot.string()});
    bool const report_written = fs::exists(out / "report.json");
    fs::remove_all(submission);
    ASSERT_TRUE(r.succeeded()) << r.output;
    EXPECT_TRUE(report_written) << "the grading's report is kept in --out";
    EXPECT_NE(r.output.find("failed render_irregular"), std::string::npos) << "the grader's report on the terminal\n" << r.output;
    EXPECT_NE(r.output.find("render_irregular - failed 0/2"), std::string::npos) << r.output;

    Image const image = PngFiles(GRADER_TEST_PNG_MODULE).read(screenshot);
    fs::remove(screenshot);
    int red = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            std::uint8_t const* p = image.at(x, y);
            red += p[0] == 255 && p[1] == 32 && p[2] == 32;
        }
    EXPECT_GT(red, 1000) << "the difference image, enlarged to the window";
}

TEST(Viewer, NamesTheExercisesThatRender)
{
    for (char const* name : {"bresenham", "normls"}) {
        CommandResult const r = run_viewer({grader_path().string(), "view", name});
        EXPECT_EQ(r.status.code, 2) << r.output;
        EXPECT_NE(r.output.find("those that do are phong, normals, uv_grid, tangent_space, parallax, env_mapping"),
                  std::string::npos) << r.output;
    }
    EXPECT_NE(run_viewer({grader_path().string(), "view", "normls"}).output.find("did you mean normals?"), std::string::npos);
    EXPECT_EQ(run_viewer({grader_path().string(), "view", "--size", "1"}).status.code, 2) << "a usage error exits 2, not CLI11's 105";
    EXPECT_EQ(run_viewer({grader_path().string(), "view", "--help"}).status.code, 0);
}

TEST(Viewer, WithoutADisplayItSaysSoAndFails)
{
    CommandResult const r = run_viewer({grader_path().string(), "view", "phong"});
    EXPECT_EQ(r.status.code, 3) << r.output;
    EXPECT_NE(r.output.find("grader view needs a display"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("xvfb-run -a"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace grader::testing
