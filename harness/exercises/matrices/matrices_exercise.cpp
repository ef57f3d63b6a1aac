// What matrices says of itself to the grader: its title, its tests, its judge and its charts
// (the model, view and projection matrices). Its language and prerequisites are in CMakeLists.txt beside.
#include "matrices_cases.hpp"

#include "catalog/catalog.hpp"
#include "cases/find_test.hpp"

namespace grader {

Verdict judge_matrices(const JudgeInput& input);  // matrices_judge.cpp
std::vector<Chart> matrices_charts(Measurer& measurer);  // matrices_charts.cpp

ExerciseSpec matrices_exercise()
{
    ExerciseSpec spec;
    spec.title = "Transformation matrices (notes 1.5, 2.2)";
    spec.tests = cases::test_names(cases::matrices::tests());
    spec.shader_files = {};
    spec.judge = judge_matrices;
    spec.charts = {{"depth", matrices_charts}};
    return spec;
}

}  // namespace grader
