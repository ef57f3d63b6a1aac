// What parallax says of itself to the grader: its title, its tests, its judge and its charts
// (a fragment shader's parallax offset). Its language and prerequisites are in CMakeLists.txt beside.
#include "parallax_cases.hpp"

#include "catalog/catalog.hpp"
#include "cases/find_test.hpp"

namespace grader {

Verdict judge_parallax(const JudgeInput& input);  // parallax_judge.cpp
std::string parallax_unfinished_block(const std::string& test, const TimedBlock& block);  // parallax_judge.cpp
std::vector<Chart> parallax_charts(Measurer& measurer);  // parallax_charts.cpp

ExerciseSpec parallax_exercise()
{
    ExerciseSpec spec;
    spec.title = "Parallax mapping in GLSL (notes 3.2)";
    spec.tests = cases::parallax::test_names();
    spec.tests.push_back(cases::parallax::speed_test);  // timed: the steep march's frame against the reference's
    spec.shader_files = {"parallax.glsl"};
    // the renders too: under a seed their scenes are drawn, and the reference renders them again
    spec.judge = judge_parallax;
    spec.unfinished_block = parallax_unfinished_block;
    spec.charts = {{"parallax", parallax_charts}};
    return spec;
}

}  // namespace grader
