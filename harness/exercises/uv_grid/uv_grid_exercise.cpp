// What uv_grid says of itself to the grader: its title, its tests, its judge and its charts
// (a parametric surface sampled as a grid of triangles). Its language and prerequisites are in CMakeLists.txt beside.
#include "uv_grid_cases.hpp"

#include "catalog/catalog.hpp"
#include "cases/find_test.hpp"

namespace grader {

Verdict judge_uv_grid(const JudgeInput& input);  // uv_grid_judge.cpp
std::vector<Chart> uv_grid_charts(Measurer& measurer);  // uv_grid_charts.cpp

ExerciseSpec uv_grid_exercise()
{
    ExerciseSpec spec;
    spec.title = "Parametric surfaces as UV grids (notes 3.1)";
    spec.tests = cases::uv_grid::test_names();
    spec.shader_files = {};
    spec.judge = judge_uv_grid;
    spec.charts = {{"grid", uv_grid_charts}};
    return spec;
}

}  // namespace grader
