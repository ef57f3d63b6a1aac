// The exercises the harness knows, one folder each (harness/exercises/NAME/). An exercise's name
// is its folder's, its file name (NAME.cpp), its key in grader.json, the value of --exercise and
// its name in the reports. What its folder's CMakeLists.txt declares (grader_exercise(): the
// language, the prerequisites, whether it renders) and what its NAME_exercise.cpp says of itself
// (the title, the tests, the judge, the charts) make its entry; the catalog is the list CMake
// makes of them (exercise_registry.cpp in the build), in grader.json's order.
#pragma once

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace grader {

struct JudgeInput;
struct Verdict;
struct TimedBlock;
struct Chart;
class Measurer;

enum class Language { cpp, glsl };

// Charts of a method family (`grader chart --family NAME`), which several exercises may add to.
struct ChartMaker {
    std::string family;
    std::vector<Chart> (*charts)(Measurer&);
};

struct ExerciseSpec {
    // from the exercise's declaration (grader_exercise() in its CMakeLists.txt)
    std::string name;
    Language language = Language::cpp;
    std::vector<std::string> depends_on;  // exercises whose functions this one may call
    bool renders = false;                 // its test program draws with OpenGL (every GLSL one does)
    // from the exercise's NAME_exercise.cpp
    std::string title;
    std::vector<std::string> tests;  // the tests the harness can run, in order
    // the student's shaders besides (or as) the source file, in shaders/: compiled by the driver
    std::vector<std::string> shader_files = {};
    // compares a test's observations with the reference's (judge/verdict.hpp)
    Verdict (*judge)(const JudgeInput&) = nullptr;
    // for a timed test whose block the student's program did not finish (a timeout): what that block
    // timed, and what makes code that slow, added to the timeout's message; none when null
    std::string (*unfinished_block)(const std::string& test, const TimedBlock& block) = nullptr;
    std::vector<ChartMaker> charts = {};
    // the student's file, relative to the submission: NAME.cpp, or shaders/NAME.glsl
    std::string source_file() const { return language == Language::cpp ? name + ".cpp" : "shaders/" + name + ".glsl"; }
    // what a submission hands in for it, as the submission names them: the source file, then its other shaders
    std::vector<std::string> submitted_files() const
    {
        std::vector<std::string> files = {source_file()};
        for (std::string const& shader : shader_files)
            if ("shaders/" + shader != source_file())
                files.push_back("shaders/" + shader);
        return files;
    }
    bool has_render_tests() const;
};

// A render test is named render_*: it draws an image, judged against the reference's.
inline bool is_render_test(std::string_view test) { return test.substr(0, 7) == "render_"; }
inline bool ExerciseSpec::has_render_tests() const { return std::any_of(tests.begin(), tests.end(), [](const std::string& t) { return is_render_test(t); }); }

const std::vector<ExerciseSpec>& catalog();
const ExerciseSpec* find_exercise(std::string_view name);  // nullptr when unknown
std::string known_exercise_names();                        // "barycentric, bresenham, ..."

}  // namespace grader
