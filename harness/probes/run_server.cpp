#include "run_server.hpp"

#include "process/served_run_wire.hpp"

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <dlfcn.h>
#include <fcntl.h>
#include <link.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace grader::probe {

namespace {

namespace wire = served_run;

// What an EGL context loads at its first eglGetPlatformDisplay and eglInitialize (Mesa's EGL, and
// its software driver beside it), loaded and relocated once. Where they are not (another driver),
// each run loads them as a fresh program would: slower, the same.
void load_the_gl_driver()
{
    void* const egl = dlopen("libEGL_mesa.so.0", RTLD_NOW | RTLD_GLOBAL);
    char folder[PATH_MAX] = "";
    if (!egl || dlinfo(egl, RTLD_DI_ORIGIN, folder) != 0)
        return;
    dlopen((std::string(folder) + "/dri/swrast_dri.so").c_str(), RTLD_NOW | RTLD_GLOBAL);
}

struct Request {
    wire::Request head;
    std::vector<std::string> strings;  // the arguments, the variables, the working folder
    int descriptors[wire::descriptors] = {-1, -1, -1};
    void close_descriptors()
    {
        for (int& fd : descriptors)
            if (fd >= 0)
                close(std::exchange(fd, -1));
    }
};

// One request, whole, with its three descriptors; nothing where it is not one.
std::optional<Request> receive(int connection)
{
    std::vector<char> bytes(wire::request_cap);
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int) * wire::descriptors)];
    iovec io{bytes.data(), bytes.size()};
    msghdr message = wire::message_of(io, control, sizeof control);
    ssize_t const n = recvmsg(connection, &message, MSG_CMSG_CLOEXEC | MSG_DONTWAIT);
    Request request;
    int received = 0;
    for (cmsghdr* c = n > 0 ? CMSG_FIRSTHDR(&message) : nullptr; c; c = CMSG_NXTHDR(&message, c))
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_RIGHTS)
            for (std::size_t k = 0; k < (c->cmsg_len - CMSG_LEN(0)) / sizeof(int); ++k) {
                int fd;
                std::memcpy(&fd, CMSG_DATA(c) + k * sizeof(int), sizeof fd);
                if (received < wire::descriptors)
                    request.descriptors[received++] = fd;
                else
                    close(fd);
            }
    auto const refused = [&] {
        request.close_descriptors();
        return std::nullopt;
    };
    if (n < ssize_t(sizeof request.head) || (message.msg_flags & (MSG_TRUNC | MSG_CTRUNC)) ||
        received != wire::descriptors)
        return refused();
    std::memcpy(&request.head, bytes.data(), sizeof request.head);
    wire::Request const& head = request.head;
    if (head.magic != wire::magic || head.argument_count == 0 || head.argument_count > 4096 ||
        head.variable_count > 4096)
        return refused();
    char const* text = bytes.data() + sizeof head;
    char const* const end = bytes.data() + n;
    while (request.strings.size() < std::size_t(head.argument_count) + head.variable_count + 1) {
        auto const* const zero = static_cast<char const*>(std::memchr(text, 0, std::size_t(end - text)));
        if (!zero)
            return refused();
        request.strings.emplace_back(text, zero);
        text = zero + 1;
    }
    return request;
}

void set_limit(int resource, rlim_t value)
{
    rlimit const limit{value, value};
    setrlimit(resource, &limit);
}

// In the forked child: it becomes the run a spawn would have started, then does main's work.
[[noreturn]] void become_the_run(Request& request, pid_t server, int (*run)(int, char**))
{
    setsid();
    int moved[wire::descriptors];
    for (int k = 0; k < wire::descriptors; ++k)
        moved[k] = fcntl(request.descriptors[k], F_DUPFD, 10);
    int const null_fd = open("/dev/null", O_RDONLY);
    dup2(null_fd, 0);
    dup2(moved[0], 1);
    dup2(moved[0], 2);
    dup2(moved[1], 3);
    dup2(moved[2], 4);
    if (syscall(SYS_close_range, 5, ~0U, 0) != 0)
        for (int fd = 5; fd < 4096; ++fd)
            close(fd);

    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    for (int signal = 1; signal < NSIG; ++signal)
        sigaction(signal, &default_action, nullptr);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);

    wire::Request const& head = request.head;
    set_limit(RLIMIT_CORE, 0);
    if (head.cpu_seconds > 0)
        set_limit(RLIMIT_CPU, rlim_t(head.cpu_seconds + 0.999));
    if (head.memory_bytes > 0)
        set_limit(RLIMIT_AS, head.memory_bytes);
    if (head.file_bytes > 0)
        set_limit(RLIMIT_FSIZE, head.file_bytes);
    if (head.processes > 0)
        set_limit(RLIMIT_NPROC, rlim_t(head.processes));
    if (head.open_files > 0)
        set_limit(RLIMIT_NOFILE, rlim_t(head.open_files));
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != server)
        _exit(126);
    std::string const& folder = request.strings.back();
    if (!folder.empty() && chdir(folder.c_str()) != 0)
        _exit(127);

    static std::vector<char*> arguments, variables;
    for (std::size_t k = 0; k < head.argument_count; ++k)
        arguments.push_back(request.strings[k].data());
    arguments.push_back(nullptr);
    for (std::size_t k = head.argument_count; k + 1 < request.strings.size(); ++k)
        variables.push_back(request.strings[k].data());
    variables.push_back(nullptr);
    environ = variables.data();
    std::exit(run(int(head.argument_count), arguments.data()));
}

struct Run {
    int connection = -1;
    pid_t pid = 0;       // 0 until its request came
    int pidfd = -1;      // readable once it has ended
    bool hung_up = false;  // the grader closed its end: it is killed, and told nothing
};

bool same_file(const std::string& path, const struct stat& program)
{
    struct stat named {};
    return stat(path.c_str(), &named) == 0 && named.st_dev == program.st_dev && named.st_ino == program.st_ino;
}

// The request's run started, its pid sent; false where the connection is done with.
bool start(Run& run, const struct stat& program, pid_t server, int (*main_work)(int, char**))
{
    std::optional<Request> request = receive(run.connection);
    auto const answer = [&](std::int32_t pid) {
        wire::Started const started{pid};
        return send(run.connection, &started, sizeof started, MSG_NOSIGNAL) == ssize_t(sizeof started);
    };
    if (!request) {
        answer(-EINVAL);
        return false;
    }
    if (!same_file(request->strings.front(), program)) {  // another program's run: not this one's to fork
        request->close_descriptors();
        answer(-ENOEXEC);
        return false;
    }
    pid_t const pid = fork();
    if (pid == 0)
        become_the_run(*request, server, main_work);
    int const error = errno;
    request->close_descriptors();  // the child's now: the grader sees its pipes close when it ends
    if (pid < 0) {
        answer(-error);
        return false;
    }
    run.pid = pid;
    run.pidfd = int(syscall(SYS_pidfd_open, pid, 0));
    if (run.pidfd < 0) {  // a kernel without pidfds: this server cannot tell when it ends
        kill(-pid, SIGKILL);
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
        answer(-ENOSYS);
        return false;
    }
    if (!answer(pid)) {  // a grader gone: its run killed, and reaped below
        kill(-pid, SIGKILL);
        kill(pid, SIGKILL);
    }
    return true;
}

}  // namespace

int serve_runs(int listening, int (*main_work)(int, char**))
{
    struct stat program {};
    if (stat("/proc/self/exe", &program) != 0)
        return 1;
    load_the_gl_driver();
    std::signal(SIGPIPE, SIG_IGN);
    pid_t const server = getpid();
    std::vector<Run> runs;
    for (;;) {
        std::vector<pollfd> fds = {{listening, POLLIN, 0}};
        for (Run const& run : runs) {
            fds.push_back({run.hung_up ? -1 : run.connection, POLLIN, 0});
            fds.push_back({run.pidfd, POLLIN, 0});
        }
        if (poll(fds.data(), fds.size(), -1) < 0) {
            if (errno == EINTR)
                continue;
            return 1;
        }
        if (fds[0].revents & (POLLERR | POLLHUP | POLLNVAL))
            return 0;
        std::vector<Run> going_on;
        for (std::size_t k = 0; k < runs.size(); ++k) {
            Run run = runs[k];
            short const talked = fds[1 + 2 * k].revents, ended = fds[2 + 2 * k].revents;
            bool done = false;
            if (run.pid == 0 && talked) {
                done = !start(run, program, server, main_work);
            } else if (run.pid > 0 && talked) {  // a byte: kill it; its end closed: kill it, tell nobody
                char byte;
                if (recv(run.connection, &byte, 1, MSG_DONTWAIT) <= 0)
                    run.hung_up = true;
                kill(-run.pid, SIGKILL);
                kill(run.pid, SIGKILL);  // before its setsid(), its group is not yet its own
            }
            int raw = 0;
            rusage usage{};
            pid_t const reaped = run.pid > 0 && ended ? wait4(run.pid, &raw, WNOHANG, &usage) : 0;
            if (reaped == run.pid || reaped < 0) {  // (gone without a status: as killed)
                if (reaped < 0)
                    raw = SIGKILL;
                kill(-run.pid, SIGKILL);  // whatever it left in its group
                wire::Ended const report{raw, 0, usage.ru_utime.tv_sec * 1000000 + usage.ru_utime.tv_usec,
                                         usage.ru_stime.tv_sec * 1000000 + usage.ru_stime.tv_usec};
                if (!run.hung_up)
                    send(run.connection, &report, sizeof report, MSG_NOSIGNAL);
                done = true;
            }
            if (done) {
                close(run.connection);
                if (run.pidfd >= 0)
                    close(run.pidfd);
            } else {
                going_on.push_back(run);
            }
        }
        runs = std::move(going_on);
        if (fds[0].revents & POLLIN) {
            int const connection = accept4(listening, nullptr, nullptr, SOCK_CLOEXEC);
            ucred peer{};
            socklen_t size = sizeof peer;
            if (connection >= 0 &&
                (getsockopt(connection, SOL_SOCKET, SO_PEERCRED, &peer, &size) != 0 || peer.uid != getuid()))
                close(connection);  // another user's: none but the grader's own asks for the reference's runs
            else if (connection >= 0)
                runs.push_back({connection});
        }
    }
}

}  // namespace grader::probe
