// grader gradescope-package and grader release: what an instructor hands out.
#include "commands.hpp"

#include "lms/gradescope_package.hpp"
#include "lms/release_kit.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace grader::cli {

int gradescope_package(const std::string& out, const std::string& rubric_path)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    fs::path const rubric_file = rubric_path.empty() ? toolchain.repository / "grader.json" : fs::path(rubric_path);
    grader::Rubric const rubric = grader::load_rubric(rubric_file);  // a broken rubric is refused here, not on Gradescope
    grader::PackageContents const made = grader::write_gradescope_package(toolchain.repository, rubric_file, out);
    fmt::print("Wrote {}: {} files, {:.1f} MiB unpacked, {} exercises, {:g} points\n", out, made.files,
               made.bytes / 1048576.0, rubric.exercises.size(), rubric.max_score());
    fmt::print("On Gradescope: a Programming Assignment, Autograder: Zip file upload, base image Ubuntu 22.04;\n"
               "building the image takes a few minutes (packages, then the grader). Students hand in their\n"
               "files, a .zip of their project folder, or their repository.\n");
    return graded;
}

int release(const std::string& kit, const std::string& rubric_path)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    fs::path const rubric_file = rubric_path.empty() ? toolchain.repository / "grader.json" : fs::path(rubric_path);
    grader::Rubric const rubric = grader::load_rubric(rubric_file);
    grader::ReleasedKit made;
    try {
        made = grader::write_release_kit(toolchain, rubric_file, kit);
    } catch (grader::ReleaseError const& e) {
        throw UsageError(e.what());
    }
    fmt::print("Wrote the starter kit {}: {} files, no solutions\n", kit, made.files);
    if (made.hidden_tests.empty())
        fmt::print("Hidden tests left out: none (mark a test \"visibility\": \"hidden\" in the rubric to keep it out)\n");
    else
        fmt::print("Hidden tests left out ({}): {}\n", made.hidden_tests.size(), fmt::join(made.hidden_tests, ", "));
    if (!made.timed_tests.empty())
        fmt::print("Timed tests left out ({}; the kit has no reference to time against): {}\n", made.timed_tests.size(),
                   fmt::join(made.timed_tests, ", "));
    fmt::print("Prebuilt from this build: {}\n", fmt::join(made.prebuilt, ", "));
    fmt::print("Check it: cd {} && ./setup.sh && build/grader grade\n", kit);
    return graded;
}

}  // namespace grader::cli
