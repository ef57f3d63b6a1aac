// `grader release DIR`: the student starter kit, a folder to hand out (or to make the GitHub
// Classroom template repository from). It has what grading needs (the harness, the stubs of
// exercises/, the shaders, the reference images, setup.sh), the rubric without its hidden
// tests and its timed ones, and prebuilt/: what the references give on the public tests. No
// reference's code in any form (solutions/, objects: a student could hand in its machine code),
// so scanline and uv_grid are built with the student's own bresenham, barycentric and normals,
// and there is no speed test; no hidden test's points or expected values, none of the grader's
// own tests. Also .github/workflows/classroom.yml and a README for students.
#pragma once

#include "toolchain/toolchain.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace grader {

struct ReleaseError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct ReleasedKit {
    std::size_t files = 0;
    std::vector<std::string> hidden_tests;   // left out: EXERCISE.TEST
    std::vector<std::string> timed_tests;    // left out too: there is no reference to time against
    std::vector<std::string> prebuilt;       // what prebuilt/ holds, relative to the kit
};

// `kit` must not exist or be empty (replace: remove it first). A ReleaseError says why not.
ReleasedKit write_release_kit(const Toolchain& toolchain, const std::filesystem::path& rubric_file,
                              const std::filesystem::path& kit);

}  // namespace grader
