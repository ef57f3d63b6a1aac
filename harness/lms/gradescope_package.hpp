// `grader gradescope-package`: the autograder zip Gradescope asks for. At its root setup.sh
// (packages and build, run once when Gradescope builds the image) and run_autograder (one
// submission: `grader grade --submission`, then results.json), both from deploy/gradescope/;
// under grader/ the part of this repository that grading needs (harness, exercises, shaders,
// solutions, reference images, the rubric as grader.json), without tests, benchmarks or builds.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct PackageContents {
    std::size_t files = 0;
    std::size_t bytes = 0;
};

PackageContents write_gradescope_package(const std::filesystem::path& repository, const std::filesystem::path& rubric,
                                         const std::filesystem::path& zip);

}  // namespace grader
