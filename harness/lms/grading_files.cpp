#include "grading_files.hpp"

#include <algorithm>
#include <stdexcept>

namespace grader {

namespace fs = std::filesystem;

namespace {

// Dot files, and an exercise's own tests (harness/exercises/NAME/tests/: its calibration, which
// holds mutations of its reference, its alternative solutions and its test cases), which grading
// never reads.
bool hidden(const fs::path& relative)
{
    std::string const name = relative.filename().string();
    if (!name.empty() && name[0] == '.')
        return true;
    auto part = relative.begin();
    auto const next = [&] { return part == relative.end() ? std::string() : (part++)->string(); };
    return next() == "harness" && next() == "exercises" && !next().empty() && next() == "tests" && part == relative.end();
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
            if (hidden(it->path().lexically_relative(repository)))
                it.disable_recursion_pending();
            else if (it->is_regular_file())
                files.push_back(it->path().lexically_relative(repository).generic_string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace grader
