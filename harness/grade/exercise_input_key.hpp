// What decides an exercise's results, as one fingerprint (batch/content_key.hpp): the grader's
// program and the exercise's own parts of the build (its test program, the reference's
// observations, programs and images, the headers and shaders it is compiled or drawn with), the
// rubric but for the other exercises' parts, the confinement, the seed its cases are drawn from,
// and the files handed in for it and for the exercises it builds on (its speed test runs the
// student's own). The same key, the same results: `grader grade --reuse` keeps them.
#pragma once

#include "catalog/catalog.hpp"
#include "rubric/rubric.hpp"
#include "toolchain/toolchain.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace grader {

std::string exercise_input_key(const Toolchain& toolchain, const ExerciseSpec& exercise, const Rubric& rubric,
                               const std::filesystem::path& source_dir, std::uint64_t seed, const std::string& isolation);

}  // namespace grader
