// What scanline says of itself to the grader: its title, its tests, its judge and its charts
// (the pixels of a triangle, by its edge table, and how fast). Its language and prerequisites are in CMakeLists.txt beside.
#include "scanline_cases.hpp"

#include "catalog/catalog.hpp"
#include "cases/find_test.hpp"

namespace grader {

Verdict judge_scanline(const JudgeInput& input);  // scanline_judge.cpp
std::string scanline_unfinished_block(const std::string& test, const TimedBlock& block);  // scanline_judge.cpp
std::vector<Chart> scanline_charts(Measurer& measurer);  // scanline_charts.cpp

ExerciseSpec scanline_exercise()
{
    ExerciseSpec spec;
    spec.title = "Scanline rasterization (notes 2.3, 2.5)";
    spec.tests = cases::test_names(cases::scanline::tests());
    spec.shader_files = {};
    spec.judge = judge_scanline;
    spec.unfinished_block = scanline_unfinished_block;
    spec.charts = {{"rasterization", scanline_charts}};
    return spec;
}

}  // namespace grader
