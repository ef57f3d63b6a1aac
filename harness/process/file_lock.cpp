#include "file_lock.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace grader {

FileLock::FileLock(const std::filesystem::path& path, Mode mode)
    : fd_(open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644))
{
    if (fd_ < 0)
        throw std::runtime_error("cannot open the lock " + path.string() + ": " + std::strerror(errno));
    while (flock(fd_, mode == Mode::shared ? LOCK_SH : LOCK_EX) != 0)
        if (errno != EINTR)
            throw std::runtime_error("cannot lock " + path.string() + ": " + std::strerror(errno));
}

FileLock::FileLock(FileLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

FileLock& FileLock::operator=(FileLock&& other) noexcept
{
    if (this != &other) {
        if (fd_ >= 0)
            close(fd_);
        fd_ = other.fd_;
        other.fd_ = -1;
    }
    return *this;
}

FileLock::~FileLock()
{
    if (fd_ >= 0)
        close(fd_);  // releases the lock
}

}  // namespace grader
