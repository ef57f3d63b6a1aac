// An exclusive lock on a file (flock), held for the object's lifetime: how graders running side
// by side (a batch's jobs) take turns at the timed tests. Default-constructed, it holds nothing.
#pragma once

#include <filesystem>

namespace grader {

class FileLock {
public:
    FileLock() = default;
    explicit FileLock(const std::filesystem::path& path);  // waits for the lock
    FileLock(FileLock&& other) noexcept;
    FileLock& operator=(FileLock&&) = delete;
    ~FileLock();

private:
    int fd_ = -1;
};

}  // namespace grader
