// parallax's own tests: its seeded test, its renders' scenes and its cases as data.
#include "support/exercise_tests.hpp"
#include "exercises/parallax/parallax_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::parallax::unit_tests(), "parallax_offset").cases, [](auto const& c) {
        return fmt::format("{} && {} && {}", glsl("uv", c.uv), glsl("V_tangent", c.V), glsl("height_scale", c.height_scale));
    });
}

INSTANTIATE_TEST_SUITE_P(parallax, SeededTest,
                         ::testing::Values(Seeded{.exercise = "parallax",
                                                  .test = "parallax_offset",
                                                  .function = "vec2 parallax_uv(",
                                                  .stub_answer = "vec2(0.0)",
                                                  .drawn = 3,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(parallax, PublicCases,
                         ::testing::Values(CaseList{.exercise = "parallax",
                                                    .tests = [] { return nlohmann::json(cases::parallax::unit_tests()); },
                                                    .periods = true}));

INSTANTIATE_TEST_SUITE_P(parallax, RenderScenes, ::testing::Values(Scenes{"parallax", [] {
                             std::vector<std::string> scenes;
                             for (auto const& t : cases::parallax::render_tests())
                                 scenes.push_back(fmt::format("{} {}", t.view_degrees, t.azimuth_degrees));
                             return scenes;
                         }}));

}  // namespace
}  // namespace grader::testing
