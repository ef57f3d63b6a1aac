// Stage 1 of the flow for a GLSL exercise: the student's shaders/NAME.glsl is copied into a
// private folder and compiled, pasted into the harness's shaders, by the GPU's driver in a child
// process (the prebuilt test program's pseudo-test compile_shaders). The driver's messages come
// back against the student's file and line, with the line quoted.
#pragma once

#include "build/build_test_program.hpp"
#include "rubric/rubric.hpp"

namespace grader {

BuildResult build_shader_program(const Toolchain& toolchain, const ExerciseSpec& exercise,
                                 const std::filesystem::path& source_dir, const std::filesystem::path& work_dir,
                                 const Limits& limits);

}  // namespace grader
