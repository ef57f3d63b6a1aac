// What tangent_space says of itself to the grader: its title, its tests, its judge and its charts
// (tangents of a mesh, and the shader that maps normals with them). Its language and prerequisites are in CMakeLists.txt beside.
#include "tangent_space_cases.hpp"

#include "catalog/catalog.hpp"
#include "cases/find_test.hpp"

namespace grader {

Verdict judge_tangent_space(const JudgeInput& input);  // tangent_space_judge.cpp

ExerciseSpec tangent_space_exercise()
{
    ExerciseSpec spec;
    spec.title = "Tangent space and normal mapping (notes 3.2)";
    spec.tests = cases::tangent_space::test_names();
    spec.shader_files = {"normal_map.glsl"};
    // the renders too: under a seed their scenes are drawn, and the reference renders them again
    spec.judge = judge_tangent_space;
    spec.charts = {};
    return spec;
}

}  // namespace grader
