// normals' own tests: its seeded test, its renders' scenes, its cases as data, and its speed test's
// points for the reference's code, a slow variant and a quadratic one_ring.
#include "support/exercise_tests.hpp"
#include "support/grader_fixture.hpp"
#include "exercises/normals/normals_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::normals::tests(), "irregular_mesh").meshes, [](auto const& mesh) {
        std::size_t const middle = mesh.position.size() / 2;
        return fmt::format("position.size() == {}u && connectivity.size() == {}u && "
                           "glm::distance(position[{}], {}) < 1e-6f && glm::distance(position.back(), {}) < 1e-6f",
                           mesh.position.size(), mesh.connectivity.size(), middle, cpp(mesh.position[middle]),
                           cpp(mesh.position.back()));
    });
}

INSTANTIATE_TEST_SUITE_P(normals, SeededTest,
                         ::testing::Values(Seeded{.exercise = "normals",
                                                  .test = "irregular_mesh",
                                                  .function = "std::vector<glm::vec3> vertex_normals(",
                                                  .stub_answer = "{}",
                                                  .drawn = 2,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(normals, PublicCases,
                         ::testing::Values(CaseList{.exercise = "normals",
                                                    .tests = [] { return nlohmann::json(cases::normals::tests()); },
                                                    .exempt = {"speed"}}));  // its meshes are drawn as it runs

INSTANTIATE_TEST_SUITE_P(normals, RenderScenes,
                         ::testing::Values(Scenes{"normals", [] { return eyes_and_lights(cases::normals::render_tests()); }}));

// The speed test alone (grader.json's normals.speed, in a rubric of its own: no render to wait for),
// graded several times: the reference's code full marks every time (ratio about 1), the
// calibration's slow variant (everything computed five times: ratio about 4) some of the points
// and not all, and its quadratic one_ring none, stopped at its block's 1 s and told why. The
// ratios sit far from the bounds (2 and 6), and CPU time does not grow with the machine's load:
// these hold beside busy loops and under ctest -j 2. (Within the bounds a loaded machine may move
// the slow variant's points by a 5 % step or two: build/bench/speed_spread measures it.)
TEST(NormalsSpeed, TheSpeedTestGivesTheReferenceAllASlowVariantSomeAQuadraticRingNone)
{
    fs::path const rubric = rubric_of_one_test("normals", "speed");
    fs::path const slow = calibration_variant("normals", "slow", "normals_and_rings_computed_five_times");
    fs::path const quadratic = calibration_variant("normals", "known_wrong", "one_ring_scans_every_triangle_per_vertex");
    auto const speed_test = [&](const fs::path& source) { return graded_alone(source, "normals", "speed", rubric); };

    for (int run = 0; run < 4; ++run) {
        nlohmann::json const t = speed_test(repository() / "solutions");
        EXPECT_EQ(t["score"], 2.0) << t["output"];
        EXPECT_EQ(t["status"], "passed") << t["output"];
        EXPECT_NE(timed_rounds(t["output"]), TimedRounds::other)
            << "right answers: every block timed, or full marks to spare after 8\n" << t["output"];
    }
    for (int run = 0; run < 2; ++run) {
        nlohmann::json const t = speed_test(slow);
        EXPECT_EQ(timed_rounds(t["output"]), TimedRounds::all) << "between the bounds: every block timed\n" << t["output"];
        EXPECT_GT(t["score"].get<double>(), 0.0) << t["output"];
        EXPECT_LT(t["score"].get<double>(), 2.0) << t["output"];
        for (char const* function : {"one_ring took", "vertex_normals took"})  // each function's ratio, and what costs
            EXPECT_NE(t["output"].get<std::string>().find(function), std::string::npos) << t["output"];
    }
    for (int run = 0; run < 3; ++run) {
        nlohmann::json const t = speed_test(quadratic);
        EXPECT_EQ(t["score"], 0.0) << t["output"];
        EXPECT_EQ(t["status"], "timeout") << t["output"];
        std::string const output = t["output"];
        for (char const* said : {"more than 1 s of CPU time", "The block timed one_ring", "is quadratic",
                                 "build the rings in one pass over the triangles"})
            EXPECT_NE(output.find(said), std::string::npos) << said << "\n" << output;
    }
    for (fs::path const& made : {rubric.parent_path(), slow, quadratic})
        fs::remove_all(made);
}

}  // namespace
}  // namespace grader::testing
