// normals' own tests: its seeded test, its renders' scenes and its cases as data.
#include "support/exercise_tests.hpp"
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
                                                    .tests = [] { return nlohmann::json(cases::normals::tests()); }}));

INSTANTIATE_TEST_SUITE_P(normals, RenderScenes,
                         ::testing::Values(Scenes{"normals", [] { return eyes_and_lights(cases::normals::render_tests()); }}));

}  // namespace
}  // namespace grader::testing
