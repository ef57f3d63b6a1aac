#include "process.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <grp.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

namespace grader {

namespace {

void set_limit(int resource, rlim_t value)
{
    rlimit limit{value, value};
    setrlimit(resource, &limit);
}

void close_inherited_descriptors(int first)
{
#ifdef SYS_close_range
    if (syscall(SYS_close_range, first, ~0U, 0) == 0)
        return;
#endif
    for (int fd = first; fd < 4096; ++fd)
        close(fd);
}

std::vector<char*> c_strings(std::vector<std::string>& strings)
{
    std::vector<char*> pointers;
    for (std::string& s : strings)
        pointers.push_back(s.data());
    pointers.push_back(nullptr);
    return pointers;
}

}  // namespace

std::string ExitStatus::describe() const
{
    if (!signaled)
        return "exited with code " + std::to_string(code);
    char const* name = sigabbrev_np(code);
    return std::string("killed by SIG") + (name ? name : std::to_string(code)) + " (" + strsignal(code) + ")";
}

Child Child::spawn(const SpawnOptions& options)
{
    if (options.argv.empty())
        throw std::runtime_error("spawn: empty command");
    // a child that exits while the grader writes to it must not kill the grader: writes to its
    // pipes fail with EPIPE instead (the child gets the default back before exec)
    static bool const ignoring_sigpipe = std::signal(SIGPIPE, SIG_IGN) != SIG_ERR;
    (void)ignoring_sigpipe;

    // everything the child needs is prepared before fork: after it, only async-signal-safe calls
    std::vector<std::string> argv = options.argv, environment = options.environment;
    std::vector<char*> argv_c = c_strings(argv), env_c = c_strings(environment);
    std::string const cwd = options.working_directory.string();
    std::vector<gid_t> const groups(options.groups.begin(), options.groups.end());  // prepared before fork

    int out_pipe[2], obs_pipe[2] = {-1, -1}, ack_pipe[2] = {-1, -1}, exec_error_pipe[2];
    if (pipe2(out_pipe, O_CLOEXEC) != 0 || pipe2(exec_error_pipe, O_CLOEXEC) != 0 ||
        (options.observation_pipe && (pipe2(obs_pipe, O_CLOEXEC) != 0 || pipe2(ack_pipe, O_CLOEXEC) != 0)))
        throw std::runtime_error(std::string("spawn: pipe: ") + std::strerror(errno));

    pid_t const pid = fork();
    if (pid < 0)
        throw std::runtime_error(std::string("spawn: fork: ") + std::strerror(errno));

    if (pid == 0) {
        // move the pipe ends out of the way, then lay out 0 stdin, 1+2 output, 3 observations,
        // 4 acknowledgements, 5 the exec-error report (close-on-exec), and close everything else
        setpgid(0, 0);
        int const out_w = fcntl(out_pipe[1], F_DUPFD, 10);
        int const obs_w = options.observation_pipe ? fcntl(obs_pipe[1], F_DUPFD, 10) : -1;
        int const ack_r = options.observation_pipe ? fcntl(ack_pipe[0], F_DUPFD, 10) : -1;
        int const err_w = fcntl(exec_error_pipe[1], F_DUPFD, 10);
        int const null_fd = open("/dev/null", O_RDONLY);
        dup2(null_fd, 0);
        dup2(out_w, 1);
        dup2(out_w, 2);
        if (obs_w >= 0)
            dup2(obs_w, 3);
        else
            close(3);
        if (ack_r >= 0)
            dup2(ack_r, 4);
        else
            close(4);
        dup3(err_w, 5, O_CLOEXEC);
        close_inherited_descriptors(6);

        struct sigaction default_action {};
        default_action.sa_handler = SIG_DFL;
        sigaction(SIGPIPE, &default_action, nullptr);
        set_limit(RLIMIT_CORE, 0);
        if (options.limits.cpu_seconds > 0)
            set_limit(RLIMIT_CPU, rlim_t(options.limits.cpu_seconds + 0.999));
        if (options.limits.memory_bytes > 0)
            set_limit(RLIMIT_AS, options.limits.memory_bytes);
        if (options.limits.file_bytes > 0)
            set_limit(RLIMIT_FSIZE, options.limits.file_bytes);
        if (options.limits.processes > 0)
            set_limit(RLIMIT_NPROC, rlim_t(options.limits.processes));
        if (options.user && (setgroups(groups.size(), groups.data()) != 0 || setgid(*options.user) != 0 ||
                             setuid(*options.user) != 0))
            _exit(126);
        int e = 0;
        if (!cwd.empty() && chdir(cwd.c_str()) != 0) {
            e = -errno;  // negative: the working folder, not the program
        } else {
            execve(argv_c[0], argv_c.data(), env_c.data());
            e = errno;
        }
        [[maybe_unused]] ssize_t written = write(5, &e, sizeof e);
        _exit(127);
    }

    setpgid(pid, pid);
    close(out_pipe[1]);
    close(exec_error_pipe[1]);
    if (options.observation_pipe) {
        close(obs_pipe[1]);
        close(ack_pipe[0]);
    }

    int exec_errno = 0;
    ssize_t const n = read(exec_error_pipe[0], &exec_errno, sizeof exec_errno);
    close(exec_error_pipe[0]);

    Child child;
    child.pid_ = pid;
    child.signal_in_exit_code_ = options.signal_in_exit_code;
    child.out_fd_ = out_pipe[0];
    child.obs_fd_ = obs_pipe[0];
    child.ack_fd_ = ack_pipe[1];
    if (child.ack_fd_ >= 0)  // the grader never blocks writing to a child that does not read
        fcntl(child.ack_fd_, F_SETFL, fcntl(child.ack_fd_, F_GETFL) | O_NONBLOCK);
    if (n == sizeof exec_errno) {
        child.wait();
        if (exec_errno < 0)
            throw std::runtime_error("cannot enter the folder " + cwd + " to run " + options.argv[0] + ": " +
                                     std::strerror(-exec_errno));
        throw std::runtime_error("cannot run " + options.argv[0] + ": " + std::strerror(exec_errno));
    }
    return child;
}

Child::Child(Child&& other) noexcept
    : pid_(other.pid_), out_fd_(other.out_fd_), obs_fd_(other.obs_fd_), ack_fd_(other.ack_fd_), status_(other.status_),
      signal_in_exit_code_(other.signal_in_exit_code_)
{
    other.pid_ = -1;
    other.out_fd_ = other.obs_fd_ = other.ack_fd_ = -1;
}

Child::~Child()
{
    if (pid_ > 0 && !status_) {
        kill_group();
        wait();
    }
    if (out_fd_ >= 0)
        close(out_fd_);
    if (obs_fd_ >= 0)
        close(obs_fd_);
    if (ack_fd_ >= 0)
        close(ack_fd_);
}

namespace {

ExitStatus decode(int raw, const rusage& usage, bool signal_in_exit_code)
{
    ExitStatus status;
    status.signaled = WIFSIGNALED(raw);
    status.code = status.signaled ? WTERMSIG(raw) : WEXITSTATUS(raw);
    if (!status.signaled && signal_in_exit_code && status.code > 128 && status.code < 128 + 65) {
        status.signaled = true;  // bubblewrap's report of its child's signal
        status.code -= 128;
    }
    status.cpu_seconds = usage.ru_utime.tv_sec + usage.ru_utime.tv_usec * 1e-6 + usage.ru_stime.tv_sec +
                         usage.ru_stime.tv_usec * 1e-6;
    return status;
}

}  // namespace

std::optional<ExitStatus> Child::try_wait()
{
    if (status_)
        return status_;
    int raw = 0;
    rusage usage{};
    pid_t const r = wait4(pid_, &raw, WNOHANG, &usage);
    if (r == pid_) {
        status_ = decode(raw, usage, signal_in_exit_code_);
        kill(-pid_, SIGKILL);  // whatever it left behind in its group
    }
    return status_;
}

ExitStatus Child::wait()
{
    while (!status_) {
        int raw = 0;
        rusage usage{};
        pid_t const r = wait4(pid_, &raw, 0, &usage);
        if (r == pid_) {
            status_ = decode(raw, usage, signal_in_exit_code_);
            kill(-pid_, SIGKILL);
        } else if (r < 0 && errno != EINTR) {
            status_ = ExitStatus{true, SIGKILL, 0};
        }
    }
    return *status_;
}

void Child::kill_group()
{
    if (pid_ > 0 && !status_) {
        kill(-pid_, SIGKILL);
        kill(pid_, SIGKILL);
    }
}

double seconds_since(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

CommandResult run_command(const SpawnOptions& options, double wall_seconds, std::size_t output_cap)
{
    auto const start = Clock::now();
    Child child = Child::spawn(options);
    CommandResult result;
    char buffer[65536];
    bool open = true;
    while (open) {
        double const left = wall_seconds - seconds_since(start);
        if (left <= 0) {
            result.timed_out = true;
            child.kill_group();
            break;
        }
        pollfd p{child.output_fd(), POLLIN, 0};
        int const ready = poll(&p, 1, int(left * 1000) + 1);
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready <= 0)
            continue;
        ssize_t const n = read(child.output_fd(), buffer, sizeof buffer);
        if (n <= 0) {
            open = false;
            continue;
        }
        std::size_t const room = output_cap > result.output.size() ? output_cap - result.output.size() : 0;
        result.output.append(buffer, std::min<std::size_t>(room, std::size_t(n)));
        if (std::size_t(n) > room) {
            result.output_truncated = true;
            child.kill_group();
            break;
        }
    }
    result.status = child.wait();
    result.wall_seconds = seconds_since(start);
    return result;
}

std::vector<std::string> minimal_environment(const std::vector<std::string>& keep)
{
    std::vector<std::string> environment = {"PATH=/usr/local/bin:/usr/bin:/bin", "LANG=C.UTF-8", "LC_ALL=C.UTF-8"};
    for (std::string const& name : keep)
        if (char const* value = std::getenv(name.c_str()))
            environment.push_back(name + "=" + value);
    return environment;
}

}  // namespace grader
