// matrices' own tests: its seeded test and its cases as data.
#include "support/exercise_tests.hpp"
#include "exercises/matrices/matrices_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::matrices::tests(), "model_matrix").cases, [](auto const& c) {
        return fmt::format("t == {} && R == {} && s == {}", cpp(c.t), cpp(c.R), cpp(c.s));
    });
}

INSTANTIATE_TEST_SUITE_P(matrices, SeededTest,
                         ::testing::Values(Seeded{.exercise = "matrices",
                                                  .test = "model_matrix",
                                                  .function = "glm::mat4 model_matrix(",
                                                  .stub_answer = "glm::mat4(0.0f)",
                                                  .drawn = 2,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(matrices, PublicCases,
                         ::testing::Values(CaseList{.exercise = "matrices",
                                                    .tests = [] { return nlohmann::json(cases::matrices::tests()); }}));

}  // namespace
}  // namespace grader::testing
