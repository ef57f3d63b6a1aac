#include "temporary_folder.hpp"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include <stdlib.h>

namespace fs = std::filesystem;

namespace grader {

namespace {

fs::path make_folder(const std::string& prefix)
{
    char const* tmp = std::getenv("TMPDIR");
    std::string pattern = (fs::path(tmp && *tmp ? tmp : "/tmp") / (prefix + "-XXXXXX")).string();
    if (!mkdtemp(pattern.data()))
        throw std::runtime_error("cannot create a temporary folder in " + fs::path(pattern).parent_path().string() + ": " +
                                 std::generic_category().message(errno));
    return pattern;
}

}  // namespace

TemporaryFolder::TemporaryFolder(const std::string& prefix) : path_(make_folder(prefix)) {}

TemporaryFolder::TemporaryFolder(const std::string& prefix, const fs::path& kept)
{
    if (kept.empty()) {
        path_ = make_folder(prefix);
        return;
    }
    fs::create_directories(kept);
    path_ = kept;
    remove_ = false;
}

TemporaryFolder::~TemporaryFolder()
{
    std::error_code ignored;
    if (remove_ && !path_.empty())
        fs::remove_all(path_, ignored);
}

}  // namespace grader
