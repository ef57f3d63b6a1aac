// What the grader and a server of runs (probes/run_server.hpp) say to each other: one run a
// connection, over a Unix socket of SOCK_SEQPACKET (each message whole or not at all).
//   the grader:  a Request, then its strings; the run's three pipe ends as SCM_RIGHTS (its output,
//                its observations, the grader's acknowledgements: the child's 1 and 2, 3, 4)
//   the server:  Started (the pid of the child it forked, or -errno), then Ended once it has
//                reaped it (wait4's status and the child's CPU time)
//   the grader:  any byte, at any time: kill the run's process group; closing its end does too.
#pragma once

#include <cstddef>
#include <cstdint>

#include <cstring>
#include <optional>
#include <string>

#include <sys/socket.h>
#include <sys/un.h>

namespace grader::served_run {

inline constexpr std::uint32_t magic = 0x31565253;  // "SRV1"

struct Request {
    std::uint32_t magic = served_run::magic;
    std::uint32_t argument_count = 0;  // argv, argv[0] the server's own program
    std::uint32_t variable_count = 0;  // the whole environment, "NAME=value"
    std::uint32_t reserved = 0;
    double cpu_seconds = 0;            // the limits, as ProcessLimits: 0 for none
    std::uint64_t memory_bytes = 0, file_bytes = 0;
    std::int32_t processes = 0, open_files = 0;
    // then the arguments, the variables and the working folder ("" for the server's), each ended by a 0
};

struct Started {
    std::int32_t pid = 0;  // > 0, or -errno: not started (then the grader starts the program itself)
};

struct Ended {
    std::int32_t raw_status = 0;  // as wait4 gives it
    std::int32_t reserved = 0;
    std::int64_t user_microseconds = 0, system_microseconds = 0;
};

inline constexpr std::size_t request_cap = std::size_t(64) << 10;  // a request's bytes, strings included
inline constexpr int descriptors = 3;

// The address of the socket at `path`; none where the path is too long for one (107 bytes at most).
inline std::optional<sockaddr_un> socket_address(const std::string& path)
{
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    if (path.size() >= sizeof address.sun_path)
        return std::nullopt;
    std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
    return address;
}

// A message of one buffer, with room for `control_size` bytes of control data (the descriptors).
inline msghdr message_of(iovec& buffer, void* control, std::size_t control_size)
{
    msghdr message{};
    message.msg_iov = &buffer;
    message.msg_iovlen = 1;
    message.msg_control = control;
    message.msg_controllen = control_size;
    return message;
}

}  // namespace grader::served_run
