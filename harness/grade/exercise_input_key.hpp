// What decides an exercise's results, as one fingerprint (batch/content_key.hpp). The harness's
// part, the same for every exercise (harness_key): the grader's program, the toolchain as loaded
// (compiler, flags, every exercise's test programs, reference programs, observations, images and
// shaders), the compiler's and the image module's files, and every public file a compiler or test
// program sees (the exercises' headers, the harness's shaders, the build's public/: precompiled
// header, prelude, test programs). The exercise's part: its part of the rubric, the confinement,
// the seed its cases are drawn from, and the files handed in for it and for the exercises it
// builds on (its speed test runs the student's own). The same key, the same results: `grader
// grade --reuse` keeps them.
#pragma once

#include "catalog/catalog.hpp"
#include "rubric/rubric.hpp"
#include "toolchain/toolchain.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace grader {

std::string harness_key(const Toolchain& toolchain);  // once per grading: it reads the public files

std::string exercise_input_key(const std::string& harness, const ExerciseSpec& exercise, const Rubric& rubric,
                               const std::filesystem::path& source_dir, std::uint64_t seed, const std::string& isolation);

}  // namespace grader
