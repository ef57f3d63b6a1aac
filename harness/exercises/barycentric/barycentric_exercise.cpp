// What barycentric says of itself to the grader: its title, its tests, its judge and its charts
// (what a point is to a triangle: barycentric coordinates, inside or out, interpolation, a ray hitting a triangle). Its language and prerequisites are in CMakeLists.txt beside.
#include "barycentric_cases.hpp"

#include "catalog/catalog.hpp"
#include "cases/find_test.hpp"

namespace grader {

Verdict judge_barycentric(const JudgeInput& input);  // barycentric_judge.cpp
std::vector<Chart> barycentric_charts(Measurer& measurer);  // barycentric_charts.cpp

ExerciseSpec barycentric_exercise()
{
    ExerciseSpec spec;
    spec.title = "Barycentric coordinates (notes 1.4)";
    spec.tests = cases::test_names(cases::barycentric::tests());
    spec.shader_files = {};
    spec.judge = judge_barycentric;
    spec.charts = {{"barycentric", barycentric_charts}};
    return spec;
}

}  // namespace grader
