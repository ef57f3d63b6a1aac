#include "disk_use.hpp"

#include "run/user_sweep.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <utility>

#include <sys/stat.h>

namespace grader {

namespace fs = std::filesystem;

namespace {

// What a file holds on disk, and at least a block: a million empty files hold no block, but use
// up the file system's inodes.
constexpr std::uintmax_t least_per_file = 4096;
std::uintmax_t allocated(const fs::path& path)
{
    struct stat st{};
    return lstat(path.c_str(), &st) == 0 ? std::max(std::uintmax_t(st.st_blocks) * 512, least_per_file) : 0;
}

std::uintmax_t allocated_below(const fs::path& folder)
{
    std::uintmax_t total = allocated(folder);
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
        total += allocated(it->path());
    return total;
}

// What `user` holds in a folder every user may write: its entries, and what it holds in the
// folders there that every user may write too.
std::uintmax_t owned_in_shared(const fs::path& folder, unsigned user, int depth)
{
    std::uintmax_t total = 0;
    std::error_code ec;
    for (auto const& entry : fs::directory_iterator(folder, fs::directory_options::skip_permission_denied, ec)) {
        struct stat st{};
        if (lstat(entry.path().c_str(), &st) != 0)
            continue;
        if (st.st_uid == user)
            total += S_ISDIR(st.st_mode) ? allocated_below(entry.path()) : std::uintmax_t(st.st_blocks) * 512;
        else if (S_ISDIR(st.st_mode) && (st.st_mode & S_IWOTH) && depth < 8)
            total += owned_in_shared(entry.path(), user, depth + 1);
    }
    return total;
}

// The files that the process `pid` holds, open or mapped, and no folder shows (removed, or made
// with O_TMPFILE), each counted once: a mapping of one page keeps a whole removed file alive,
// with no descriptor open. A confined test program is one process (its threads share what it
// holds): it may start no other (process/self_restriction.hpp). Its mappings are readable by root.
std::uintmax_t held_unseen(int pid)
{
    std::set<std::pair<dev_t, ino_t>> counted;
    std::uintmax_t total = 0;
    std::string const process = "/proc/" + std::to_string(pid);
    for (char const* held : {"/fd", "/map_files"}) {
        std::error_code ec;
        for (auto const& entry : fs::directory_iterator(process + held, ec)) {
            struct stat st{};
            if (stat(entry.path().c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_nlink == 0 &&
                counted.insert({st.st_dev, st.st_ino}).second)
                total += std::uintmax_t(st.st_blocks) * 512;
        }
    }
    return total;
}

}  // namespace

std::uintmax_t DiskUse::bytes(int program_pid) const
{
    std::uintmax_t total = scratch_.empty() ? 0 : allocated_below(scratch_);
    if (user_)
        for (char const* shared : shared_folders)
            total += owned_in_shared(shared, *user_, 0);
    if (program_pid > 0)
        total += held_unseen(program_pid);
    return total;
}

}  // namespace grader
