// uv_grid's own tests: its seeded test and its renders' scenes. Its cases are not listed as data
// for the symmetry test (keyed_tables_test.cpp): a replay cannot answer them without calling
// S(u, v), the work itself.
#include "support/exercise_tests.hpp"
#include "exercises/uv_grid/uv_grid_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::uv_grid::tests(), "counts_and_layout").grids, [](auto const& grid) {
        return fmt::format("Nu == {} && Nv == {} && glm::distance(S(0.3f, 0.7f), {}) < 1e-6f", grid.Nu, grid.Nv,
                           cpp(grid.surface.S(0.3f, 0.7f)));
    });
}

INSTANTIATE_TEST_SUITE_P(uv_grid, SeededTest,
                         ::testing::Values(Seeded{.exercise = "uv_grid",
                                                  .test = "counts_and_layout",
                                                  .function = "Mesh parametric_grid(",
                                                  .stub_answer = "{}",
                                                  .drawn = 2,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(uv_grid, RenderScenes,
                         ::testing::Values(Scenes{"uv_grid", [] { return eyes_and_lights(cases::uv_grid::render_tests()); }}));

}  // namespace
}  // namespace grader::testing
