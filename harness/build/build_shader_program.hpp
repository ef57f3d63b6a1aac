// Stage 1 of the flow for the student's shaders: they are copied from shaders/ into a private
// folder and compiled, pasted into the harness's shaders, by the GPU's driver in a child process
// (the test program's pseudo-test compile_shaders). The driver's messages come back against the
// student's file and line, with the line quoted. A grading runs compile_shaders as the first test
// of the test program's run (run_test_program's first_test_seconds), so that the driver's context
// and programs are made once; a chart checks them in a run of their own (check_student_shaders).
#pragma once

#include "build/build_test_program.hpp"
#include "rubric/rubric.hpp"
#include "run/run_test_program.hpp"

#include <map>

namespace grader {

// How long the driver may take to compile an exercise's shaders (CPU seconds), at least.
inline constexpr double shader_compile_seconds = 10;

// The student's shader files as copied, line by line, to quote the driver's messages.
using ShaderLines = std::map<std::string, std::vector<std::string>>;

// The student's shaders (exercise.shader_files), copied into exercise_dir/shaders where nothing
// that runs may change them, and the test program's argument that names them (result.run_arguments).
// A file missing or unreadable is result's failure.
ShaderLines take_student_shaders(const ExerciseSpec& exercise, const std::filesystem::path& source_dir,
                                 const std::filesystem::path& exercise_dir, BuildResult& result,
                                 std::optional<unsigned> group);

// What compile_shaders's run (`compile`, the program's `output`) says of the shaders, into result:
// their diagnostics, a compile error, the context. A driver that takes too long or crashes on them
// is the student's compile error, not the grader's.
void judge_shader_check(const ExerciseSpec& exercise, const ShaderLines& lines, const TestRun& compile,
                        const std::string& output, BuildResult& result);

// A GLSL exercise's build: its prebuilt test program, the student's shaders taken, not yet checked.
BuildResult prepare_shader_program(const Toolchain& toolchain, const ExerciseSpec& exercise,
                                   const std::filesystem::path& source_dir, const std::filesystem::path& exercise_dir,
                                   std::optional<unsigned> group, ShaderLines& lines);

// A GLSL exercise: its prebuilt test program, and the student's shader checked in a run of its own.
BuildResult build_shader_program(const Toolchain& toolchain, const ExerciseSpec& exercise,
                                 const std::filesystem::path& source_dir, const std::filesystem::path& exercise_dir,
                                 const Limits& limits, const RunOptions& running);

// The student's shaders taken and checked with result.executable run as `running` says (for a C++
// exercise that has a GLSL half too), in a run of their own; the outcome goes into result.
void check_student_shaders(const ExerciseSpec& exercise, const std::filesystem::path& source_dir,
                           const std::filesystem::path& exercise_dir, const Limits& limits, BuildResult& result,
                           const RunOptions& running);

}  // namespace grader
