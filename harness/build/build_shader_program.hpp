// Stage 1 of the flow for the student's shaders: they are copied from shaders/ into a private
// folder and compiled, pasted into the harness's shaders, by the GPU's driver in a child process
// (the test program's pseudo-test compile_shaders). The driver's messages come back against the
// student's file and line, with the line quoted.
#pragma once

#include "build/build_test_program.hpp"
#include "rubric/rubric.hpp"
#include "run/run_test_program.hpp"

namespace grader {

// A GLSL exercise: its prebuilt test program, and the student's shader checked.
BuildResult build_shader_program(const Toolchain& toolchain, const ExerciseSpec& exercise,
                                 const std::filesystem::path& source_dir, const std::filesystem::path& exercise_dir,
                                 const Limits& limits, const RunOptions& running);

// The student's shaders (exercise.shader_files), copied into exercise_dir/shaders where nothing
// that runs may change them, checked with result.executable run as `running` says (for a C++
// exercise that has a GLSL half too); the outcome goes into result. A driver that takes too long
// or crashes on them is the student's compile error, not the grader's.
void check_student_shaders(const ExerciseSpec& exercise, const std::filesystem::path& source_dir,
                           const std::filesystem::path& exercise_dir, const Limits& limits, BuildResult& result,
                           const RunOptions& running);

// How long the driver may take to compile an exercise's shaders (CPU seconds), at least.
inline constexpr double shader_compile_seconds = 10;

}  // namespace grader
