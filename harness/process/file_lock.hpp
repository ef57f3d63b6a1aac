// A lock on a file (flock), held for the object's lifetime: how graders running side by side (a
// batch's jobs) take turns at the timed tests (exclusive), and let a dependent exercise's test
// program run alone (exclusive) while the others run together (shared: grade/program_turns.hpp).
// Default-constructed, it holds nothing.
#pragma once

#include <filesystem>

namespace grader {

class FileLock {
public:
    FileLock() = default;
    enum class Mode { exclusive, shared };
    explicit FileLock(const std::filesystem::path& path, Mode mode = Mode::exclusive);  // waits for the lock
    FileLock(FileLock&& other) noexcept;
    FileLock& operator=(FileLock&& other) noexcept;
    ~FileLock();

private:
    int fd_ = -1;
};

}  // namespace grader
