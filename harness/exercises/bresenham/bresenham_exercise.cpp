// What bresenham says of itself to the grader: its title, its tests, its judge and its charts
// (the pixels of a line, in every octant, and how fast). Its language and prerequisites are in CMakeLists.txt beside.
#include "bresenham_cases.hpp"

#include "catalog/catalog.hpp"
#include "cases/find_test.hpp"

namespace grader {

Verdict judge_bresenham(const JudgeInput& input);  // bresenham_judge.cpp
std::vector<Chart> bresenham_charts(Measurer& measurer);  // bresenham_charts.cpp

ExerciseSpec bresenham_exercise()
{
    ExerciseSpec spec;
    spec.title = "Bresenham's line (notes 2.3)";
    spec.tests = cases::test_names(cases::bresenham::tests());
    spec.shader_files = {};
    spec.judge = judge_bresenham;
    spec.charts = {{"rasterization", bresenham_charts}};
    return spec;
}

}  // namespace grader
