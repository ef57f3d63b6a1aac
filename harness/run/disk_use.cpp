#include "disk_use.hpp"

#include "run/user_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include <sys/stat.h>
#include <unistd.h>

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

// Whether the process's first thread has ended while another still maps its memory, seen twice
// 10 ms apart (a process ending in exit_group passes through that state for a moment).
bool first_thread_ended_before_the_others(const std::string& process)
{
    auto another_maps = [&] {
        std::error_code ec;
        for (auto const& task : fs::directory_iterator(process + "/task", ec)) {
            std::ifstream maps(task.path() / "maps");
            if (std::string line; task.path().filename() != fs::path(process).filename() && std::getline(maps, line))
                return true;
        }
        return false;
    };
    if (!another_maps())
        return false;
    usleep(10000);
    std::ifstream maps(process + "/maps");
    std::string line;
    return !std::getline(maps, line) && another_maps();
}

// The files that the process `pid` holds, open or mapped, and no folder shows (removed, or made
// with O_TMPFILE), each counted once: a mapping of one page keeps a whole removed file alive,
// with no descriptor open. A confined test program is one process (its threads share what it
// holds: process/self_restriction.hpp): it may start no other. Its mappings are readable by root.
// Every thread's descriptors are read. Once the first thread has ended while others go on,
// /proc/PID/fd, maps and map_files list nothing (red team 51 ended it and held 240 MiB of
// removed files unseen): what such a process maps cannot be seen, and it counts as past any bound.
// Of its mappings, only those /proc/PID/maps marks " (deleted)" (which the kernel writes after
// the path of every file no folder holds, and a newline in a path escaped, so no name can hide
// one), or names as shared memory of no file ("[anon_shmem:NAME]", a kernel's with
// CONFIG_ANON_VMA_NAME), are looked at: a GL program maps some 500 pieces of libraries, and a
// stat of each, ten times a second, was most of the grader's reading of the disk's use.
std::uintmax_t held_unseen(int pid)
{
    std::set<std::pair<dev_t, ino_t>> counted;
    std::uintmax_t total = 0;
    auto count = [&](const std::string& path) {
        struct stat st{};
        if (stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_nlink == 0 &&
            counted.insert({st.st_dev, st.st_ino}).second)
            total += std::uintmax_t(st.st_blocks) * 512;
    };
    std::string const process = "/proc/" + std::to_string(pid);
    std::string_view const deleted = " (deleted)";
    bool mapped = false;
    std::ifstream maps(process + "/maps");
    for (std::string line; std::getline(maps, line);) {
        mapped = true;
        unsigned long start = 0, end = 0;
        bool const no_folder_holds_it =
            (line.size() > deleted.size() && line.compare(line.size() - deleted.size(), deleted.size(), deleted) == 0) ||
            line.find(" [anon_shmem:") != std::string::npos;
        if (no_folder_holds_it && std::sscanf(line.c_str(), "%lx-%lx", &start, &end) == 2)
            count(fmt::format("{}/map_files/{:x}-{:x}", process, start, end));
    }
    if (!mapped && first_thread_ended_before_the_others(process))
        return std::numeric_limits<std::uintmax_t>::max();
    std::error_code ec;
    for (auto const& task : fs::directory_iterator(process + "/task", ec)) {
        std::error_code ignored;
        for (auto const& entry : fs::directory_iterator(task.path() / "fd", ignored))
            count(entry.path());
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
    if (program_pid > 0) {
        std::uintmax_t const held = held_unseen(program_pid);
        total = held > std::numeric_limits<std::uintmax_t>::max() - total ? std::numeric_limits<std::uintmax_t>::max()
                                                                          : total + held;
    }
    return total;
}

}  // namespace grader
