// A child forked by a server of runs (probes/run_server.hpp) rather than spawned: the same pipes
// and the same Child for the grader, but its server reaps it and says how it ended.
#include "process.hpp"

#include "process/served_run_wire.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

namespace grader {

namespace wire = served_run;

namespace {

// How long the grader waits for a server to fork the run before starting the program itself.
constexpr int started_wait_ms = 10000;

struct Descriptor {
    int fd = -1;
    ~Descriptor()
    {
        if (fd >= 0)
            close(fd);
    }
    int take() { return std::exchange(fd, -1); }
};

int connected_to(const std::filesystem::path& socket_path)
{
    std::optional<sockaddr_un> const address = wire::socket_address(socket_path.string());
    if (!address)
        return -1;
    int const fd = socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
    if (fd >= 0 && connect(fd, reinterpret_cast<sockaddr const*>(&*address), sizeof *address) != 0) {
        close(fd);
        return -1;
    }
    return fd;
}

void append(std::string& bytes, const std::string& text)
{
    bytes += text;
    bytes += '\0';
}

}  // namespace

std::optional<Child> Child::spawn_served(const SpawnOptions& options)
{
    if (!options.observation_pipe || options.user || options.restriction || options.bubblewrap ||
        !options.pass.empty() || options.after_exit)
        return std::nullopt;
    Descriptor connection{connected_to(options.server)};
    if (connection.fd < 0)
        return std::nullopt;

    wire::Request head;
    head.argument_count = std::uint32_t(options.argv.size());
    head.variable_count = std::uint32_t(options.environment.size());
    head.cpu_seconds = options.limits.cpu_seconds;
    head.memory_bytes = options.limits.memory_bytes;
    head.file_bytes = options.limits.file_bytes;
    head.processes = options.limits.processes;
    head.open_files = options.limits.open_files;
    std::string bytes(reinterpret_cast<char const*>(&head), sizeof head);
    for (std::string const& argument : options.argv)
        append(bytes, argument);
    for (std::string const& variable : options.environment)
        append(bytes, variable);
    append(bytes, options.working_directory.string());
    if (bytes.size() > wire::request_cap)
        return std::nullopt;

    int out[2], obs[2], ack[2];
    if (pipe2(out, O_CLOEXEC) != 0)
        return std::nullopt;
    Descriptor out_r{out[0]}, out_w{out[1]};
    if (pipe2(obs, O_CLOEXEC) != 0)
        return std::nullopt;
    Descriptor obs_r{obs[0]}, obs_w{obs[1]};
    if (pipe2(ack, O_CLOEXEC) != 0)
        return std::nullopt;
    Descriptor ack_r{ack[0]}, ack_w{ack[1]};

    int const theirs[wire::descriptors] = {out_w.fd, obs_w.fd, ack_r.fd};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof theirs)] = {};
    iovec io{bytes.data(), bytes.size()};
    msghdr message = wire::message_of(io, control, sizeof control);
    cmsghdr* const c = CMSG_FIRSTHDR(&message);
    c->cmsg_level = SOL_SOCKET;
    c->cmsg_type = SCM_RIGHTS;
    c->cmsg_len = CMSG_LEN(sizeof theirs);
    std::memcpy(CMSG_DATA(c), theirs, sizeof theirs);
    if (sendmsg(connection.fd, &message, MSG_NOSIGNAL) != ssize_t(bytes.size()))
        return std::nullopt;
    // the child's ends are the server's now: the grader sees the pipes close when the child ends
    close(out_w.take());
    close(obs_w.take());
    close(ack_r.take());

    pollfd answer{connection.fd, POLLIN, 0};
    int ready;
    while ((ready = poll(&answer, 1, started_wait_ms)) < 0 && errno == EINTR) {
    }
    wire::Started started;
    if (ready != 1 || recv(connection.fd, &started, sizeof started, 0) != ssize_t(sizeof started) || started.pid <= 0)
        return std::nullopt;  // (closing the connection kills a run it may have started)

    Child child;
    child.pid_ = started.pid;
    child.server_fd_ = connection.take();
    child.out_fd_ = out_r.take();
    child.obs_fd_ = obs_r.take();
    child.ack_fd_ = ack_w.take();
    fcntl(child.ack_fd_, F_SETFL, fcntl(child.ack_fd_, F_GETFL) | O_NONBLOCK);
    return child;
}

// The server's report of the child's end, waited for up to timeout_ms (-1: until it comes). A
// server gone before it could say: killed, as far as the grader can tell (and it was: its children
// die with it).
std::optional<ExitStatus> Child::served_status(int timeout_ms)
{
    pollfd ready{server_fd_, POLLIN, 0};
    int n;
    while ((n = poll(&ready, 1, timeout_ms)) < 0 && errno == EINTR) {
    }
    if (n == 0)  // not yet
        return status_;
    wire::Ended ended;
    rusage usage{};
    if (n == 1 && recv(server_fd_, &ended, sizeof ended, MSG_DONTWAIT) == ssize_t(sizeof ended)) {
        usage.ru_utime = {time_t(ended.user_microseconds / 1000000), suseconds_t(ended.user_microseconds % 1000000)};
        usage.ru_stime = {time_t(ended.system_microseconds / 1000000), suseconds_t(ended.system_microseconds % 1000000)};
        reaped(ended.raw_status, usage);
    } else {
        reaped(SIGKILL, usage);  // as wait4 reports a child killed by SIGKILL
    }
    return status_;
}

}  // namespace grader
