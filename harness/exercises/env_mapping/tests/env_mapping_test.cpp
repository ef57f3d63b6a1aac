// env_mapping's own tests: its seeded test, its renders' scenes and its cases as data.
#include "support/exercise_tests.hpp"
#include "exercises/env_mapping/env_mapping_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::env_mapping::unit_tests(), "refract_basic").cases, [](auto const& c) {
        return fmt::format("{} && {} && {}", glsl("I", c.I), glsl("N", c.N), glsl("eta", c.eta));
    });
}

INSTANTIATE_TEST_SUITE_P(env_mapping, SeededTest,
                         ::testing::Values(Seeded{.exercise = "env_mapping",
                                                  .test = "refract_basic",
                                                  .function = "vec3 refracted_direction(",
                                                  .stub_answer = "vec3(0.0)",
                                                  .drawn = 2,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(env_mapping, PublicCases,
                         ::testing::Values(CaseList{.exercise = "env_mapping",
                                                    .tests = [] { return nlohmann::json(cases::env_mapping::unit_tests()); }}));

INSTANTIATE_TEST_SUITE_P(env_mapping, RenderScenes, ::testing::Values(Scenes{"env_mapping", [] {
                             std::vector<std::string> scenes;
                             for (auto const& t : cases::env_mapping::render_tests())
                                 scenes.push_back(show(t.eye) + show(t.target));
                             return scenes;
                         }}));

}  // namespace
}  // namespace grader::testing
