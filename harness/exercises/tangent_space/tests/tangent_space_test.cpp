// tangent_space's own tests: its seeded test, its renders' scenes and its cases as data.
#include "support/exercise_tests.hpp"
#include "exercises/tangent_space/tangent_space_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::tangent_space::tests(), "triangle_tangent").triangles, [](auto const& c) {
        return fmt::format("p0 == {} && p1 == {} && p2 == {} && uv0 == {} && uv1 == {} && uv2 == {}", cpp(c.p0),
                           cpp(c.p1), cpp(c.p2), cpp(c.uv0), cpp(c.uv1), cpp(c.uv2));
    });
}

INSTANTIATE_TEST_SUITE_P(tangent_space, SeededTest,
                         ::testing::Values(Seeded{.exercise = "tangent_space",
                                                  .test = "triangle_tangent",
                                                  .function = "std::optional<std::pair<glm::vec3, glm::vec3>> triangle_tangent(",
                                                  .stub_answer = "std::nullopt",
                                                  .drawn = 2,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(tangent_space, PublicCases,
                         ::testing::Values(CaseList{.exercise = "tangent_space",
                                                    .tests = [] { return nlohmann::json(cases::tangent_space::tests()); }}));

INSTANTIATE_TEST_SUITE_P(tangent_space, RenderScenes,
                         ::testing::Values(Scenes{"tangent_space", [] { return eyes_and_lights(cases::tangent_space::render_tests()); }}));

}  // namespace
}  // namespace grader::testing
