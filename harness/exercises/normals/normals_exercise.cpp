// What normals says of itself to the grader: its title, its tests, its judge and its charts
// (a mesh's vertex normals and one-rings, and how fast). Its language and prerequisites are in CMakeLists.txt beside.
#include "normals_cases.hpp"

#include "catalog/catalog.hpp"
#include "cases/find_test.hpp"

namespace grader {

Verdict judge_normals(const JudgeInput& input);  // normals_judge.cpp
std::string normals_unfinished_block(const std::string& test, const TimedBlock& block);  // normals_judge.cpp
std::vector<Chart> normals_charts(Measurer& measurer);  // normals_charts.cpp

ExerciseSpec normals_exercise()
{
    ExerciseSpec spec;
    spec.title = "Vertex normals and one-rings (notes 3.1)";
    spec.tests = cases::normals::test_names();
    spec.shader_files = {};
    spec.judge = judge_normals;
    spec.unfinished_block = normals_unfinished_block;
    spec.charts = {{"normals", normals_charts}};
    return spec;
}

}  // namespace grader
