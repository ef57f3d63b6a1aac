// What phong says of itself to the grader: its title, its tests, its judge and its charts
// (a fragment shader's Phong lighting). Its language and prerequisites are in CMakeLists.txt beside.
#include "phong_cases.hpp"

#include "catalog/catalog.hpp"
#include "cases/find_test.hpp"

namespace grader {

Verdict judge_phong(const JudgeInput& input);  // phong_judge.cpp
std::vector<Chart> phong_charts(Measurer& measurer);  // phong_charts.cpp

ExerciseSpec phong_exercise()
{
    ExerciseSpec spec;
    spec.title = "Phong shading in GLSL (notes 2.4)";
    spec.tests = cases::phong::test_names();
    spec.shader_files = {"phong.glsl"};
    // the renders too: under a seed their scenes are drawn, and the reference renders them again
    spec.judge = judge_phong;
    spec.charts = {{"shading", phong_charts}};
    return spec;
}

}  // namespace grader
