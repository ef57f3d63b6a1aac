// The exercises the harness knows. An exercise's name is its file name (NAME.cpp), its key in
// grader.json, the value of --exercise and its name in the reports.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace grader {

enum class Language { cpp, glsl };

struct ExerciseSpec {
    std::string name;
    std::string title;
    std::vector<std::string> depends_on;  // exercises whose functions this one may call
    std::vector<std::string> tests;       // the tests the harness can run, in order
    Language language = Language::cpp;
    // the student's shaders besides (or as) the source file, in shaders/: compiled by the driver
    std::vector<std::string> shader_files = {};
    // tests with cases drawn from the student's seed (cases/seed.hpp)
    std::vector<std::string> seeded_tests = {};
    // the student's file, relative to the submission: NAME.cpp, or shaders/NAME.glsl
    std::string source_file() const { return language == Language::cpp ? name + ".cpp" : "shaders/" + name + ".glsl"; }
};

const std::vector<ExerciseSpec>& catalog();
const ExerciseSpec* find_exercise(std::string_view name);  // nullptr when unknown
std::string known_exercise_names();                        // "barycentric, bresenham, ..."

}  // namespace grader
