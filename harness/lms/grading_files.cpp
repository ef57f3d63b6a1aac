#include "grading_files.hpp"

#include <algorithm>
#include <stdexcept>

namespace grader {

namespace fs = std::filesystem;

namespace {

// Dot files, and an exercise's calibration (harness/exercises/NAME/calibration.json: mutations of
// its reference, the harness's own test material), which grading never reads.
bool hidden(const fs::path& path)
{
    std::string const name = path.filename().string();
    return (!name.empty() && name[0] == '.') || (name == "calibration.json" && path.parent_path().parent_path().filename() == "exercises");
}

}  // namespace

std::vector<std::string> grading_files(const fs::path& repository, bool with_solutions)
{
    std::vector<std::string> parts = {"CMakeLists.txt", "setup.sh", "harness", "exercises", "shaders", "reference_images"};
    if (with_solutions)
        parts.push_back("solutions");
    std::vector<std::string> files;
    for (std::string const& part : parts) {
        fs::path const top = repository / part;
        if (fs::is_regular_file(top)) {
            files.push_back(part);
            continue;
        }
        if (!fs::is_directory(top))
            throw std::runtime_error(top.string() + " is missing: grading needs it");
        for (auto it = fs::recursive_directory_iterator(top); it != fs::recursive_directory_iterator(); ++it) {
            if (hidden(it->path()))
                it.disable_recursion_pending();
            else if (it->is_regular_file())
                files.push_back(it->path().lexically_relative(repository).generic_string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace grader
