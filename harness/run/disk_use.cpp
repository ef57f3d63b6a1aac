#include "disk_use.hpp"

#include <sys/stat.h>

namespace grader {

namespace fs = std::filesystem;

namespace {

std::uintmax_t allocated(const fs::path& path)
{
    struct stat st{};
    return lstat(path.c_str(), &st) == 0 ? std::uintmax_t(st.st_blocks) * 512 : 0;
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

}  // namespace

std::uintmax_t DiskUse::bytes() const
{
    std::uintmax_t total = scratch_.empty() ? 0 : allocated_below(scratch_);
    if (!user_)
        return total;
    for (char const* shared : {"/tmp", "/var/tmp", "/dev/shm"}) {
        std::error_code ec;
        for (auto const& entry : fs::directory_iterator(shared, fs::directory_options::skip_permission_denied, ec)) {
            struct stat st{};
            if (lstat(entry.path().c_str(), &st) == 0 && st.st_uid == *user_)
                total += S_ISDIR(st.st_mode) ? allocated_below(entry.path()) : std::uintmax_t(st.st_blocks) * 512;
        }
    }
    return total;
}

}  // namespace grader
