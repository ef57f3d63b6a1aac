// What env_mapping says of itself to the grader: its title, its tests, its judge (reflected and
// refracted directions, a skybox's lookup, renders in a cube map) and its chart. Its language is in
// CMakeLists.txt beside.
#include "env_mapping_cases.hpp"

#include "catalog/catalog.hpp"
#include "cases/find_test.hpp"

namespace grader {

Verdict judge_env_mapping(const JudgeInput& input);        // env_mapping_judge.cpp
std::vector<Chart> env_mapping_charts(Measurer& measurer);  // env_mapping_charts.cpp

ExerciseSpec env_mapping_exercise()
{
    ExerciseSpec spec;
    spec.title = "Environment mapping in GLSL (notes 3.2)";
    spec.tests = cases::env_mapping::test_names();
    spec.shader_files = {"env_mapping.glsl"};
    // the renders too: under a seed their scenes are drawn, and the reference renders them again
    spec.judge = judge_env_mapping;
    spec.charts = {{"directions", env_mapping_charts}};
    return spec;
}

}  // namespace grader
