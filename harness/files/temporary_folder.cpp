#include "temporary_folder.hpp"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <regex>
#include <set>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <stdlib.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace grader {

namespace {

fs::path temporary_root()
{
    char const* tmp = std::getenv("TMPDIR");
    return tmp && *tmp ? tmp : "/tmp";
}

// In each folder this class makes, so that a folder of the same name made otherwise is never taken for one
constexpr char const* marker = ".temporary-folder-of-the-grader";

// The folder locked, or -1 where another process holds it (or it cannot be opened).
int lock_folder(const fs::path& folder)
{
    int const fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd >= 0 && flock(fd, LOCK_EX | LOCK_NB) != 0) {
        close(fd);
        return -1;
    }
    return fd;
}

// Removes what graders killed outright left under this prefix: folders of this user that no
// process holds, unchanged for a minute (older than the moment between mkdtemp and the lock), that
// hold this class's marker.
void remove_abandoned_folders(const std::string& prefix)
{
    static std::mutex mutex;
    static std::set<std::string> swept;
    std::lock_guard<std::mutex> const lock(mutex);
    if (!swept.insert(prefix).second)
        return;
    std::regex const name(std::regex_replace(prefix, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                          "-[A-Za-z0-9]{6}");
    auto const now = std::chrono::system_clock::now();
    std::error_code ec;
    for (auto const& entry : fs::directory_iterator(temporary_root(), ec)) {
        struct stat st{};
        if (!std::regex_match(entry.path().filename().string(), name) || lstat(entry.path().c_str(), &st) != 0 ||
            !S_ISDIR(st.st_mode) || st.st_uid != geteuid() ||
            now - std::chrono::system_clock::from_time_t(st.st_mtime) < std::chrono::minutes(1) ||
            lstat((entry.path() / marker).c_str(), &st) != 0 || !S_ISREG(st.st_mode))
            continue;
        int const fd = lock_folder(entry.path());
        if (fd < 0)
            continue;
        std::error_code ignored;
        fs::remove_all(entry.path(), ignored);
        close(fd);
    }
}

fs::path make_folder(const std::string& prefix)
{
    std::string pattern = (temporary_root() / (prefix + "-XXXXXX")).string();
    if (!mkdtemp(pattern.data()))
        throw std::runtime_error("cannot create a temporary folder in " + fs::path(pattern).parent_path().string() + ": " +
                                 std::generic_category().message(errno));
    if (int const fd = open((fs::path(pattern) / marker).c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600); fd >= 0)
        close(fd);
    return pattern;
}

}  // namespace

TemporaryFolder::TemporaryFolder(const std::string& prefix) : path_(make_folder(prefix))
{
    lock_ = lock_folder(path_);
    remove_abandoned_folders(prefix);
}

TemporaryFolder::TemporaryFolder(const std::string& prefix, const fs::path& kept)
{
    if (kept.empty()) {
        path_ = make_folder(prefix);
        lock_ = lock_folder(path_);
        remove_abandoned_folders(prefix);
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
    if (lock_ >= 0)
        close(lock_);
}

}  // namespace grader
