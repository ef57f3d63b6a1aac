// What grading needs of this repository, as the Gradescope package and the students' kit take it:
// the build, the harness, the stubs, the shaders, the reference images (and, for the package,
// the solutions); no hidden file, no build, none of the grader's own tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

// Paths relative to the repository, sorted; throws naming a part that is missing.
std::vector<std::string> grading_files(const std::filesystem::path& repository, bool with_solutions);

}  // namespace grader
