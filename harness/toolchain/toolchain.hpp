// How to build a test program, as the harness's CMake configuration wrote it to
// BUILD/toolchain.json: the compiler, the flags (with the precompiled GLM header), and for each
// exercise the prebuilt test-program library, the reference solution and its observations.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace grader {

struct ExerciseToolchain {
    std::filesystem::path probe_library;           // the test program without the student's code
    std::filesystem::path reference_library;       // solutions/NAME.cpp compiled; empty without solutions/
    std::filesystem::path reference_observations;  // what the reference solution gave on every test
};

struct Toolchain {
    std::filesystem::path compiler;
    std::vector<std::string> compile_flags;  // for a student's file: standard, warnings, PCH, includes
    std::vector<std::string> link_flags;
    std::filesystem::path repository;        // the harness's checkout: grader.json, exercises/
    std::map<std::string, ExerciseToolchain> exercises;
};

// Throws std::runtime_error naming the file when it is missing or malformed.
Toolchain load_toolchain(const std::filesystem::path& path);

}  // namespace grader
