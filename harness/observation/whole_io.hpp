// Reading and writing a whole buffer on a file descriptor, through short reads and writes and
// interrupted calls: what the test programs and the grader exchange on their pipes.
#pragma once

#include <cerrno>
#include <cstddef>

#include <unistd.h>

namespace grader {

// false when the other end has gone (or the descriptor broke) before all of it went through
inline bool write_whole(int fd, const void* data, std::size_t size)
{
    auto const* at = static_cast<const char*>(data);
    while (size > 0) {
        ssize_t const n = ::write(fd, at, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        at += n;
        size -= std::size_t(n);
    }
    return true;
}

inline bool read_whole(int fd, void* data, std::size_t size)
{
    auto* at = static_cast<char*>(data);
    while (size > 0) {
        ssize_t const n = ::read(fd, at, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        at += n;
        size -= std::size_t(n);
    }
    return true;
}

}  // namespace grader
