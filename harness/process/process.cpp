#include "process.hpp"

#include "process/self_restriction.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

#include <dirent.h>
#include <fcntl.h>
#include <grp.h>
#include <poll.h>
#include <sched.h>
#include <time.h>
#include <pthread.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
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

// The pipes of one spawn: whatever is still open when it goes (a failed pipe2 or clone) is closed.
struct Pipes {
    int out[2] = {-1, -1}, obs[2] = {-1, -1}, ack[2] = {-1, -1}, exec_error[2] = {-1, -1}, info[2] = {-1, -1};
    int filter[2] = {-1, -1};  // [0]: a memory file holding bubblewrap's seccomp program
    static bool open(int (&ends)[2]) { return pipe2(ends, O_CLOEXEC) == 0; }
    static void close_end(int& fd)
    {
        if (fd >= 0)
            close(fd);
        fd = -1;
    }
    ~Pipes()
    {
        for (int* ends : {out, obs, ack, exec_error, info, filter}) {
            close_end(ends[0]);
            close_end(ends[1]);
        }
    }
};

}  // namespace

// Every handled or ignored signal (SIGPIPE among them) back to SIG_DFL, then the mask emptied: in
// a child that shares the grader's memory, none of the grader's handlers may run on it.
void every_signal_at_its_default()
{
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    for (int signal = 1; signal < NSIG; ++signal) {
        struct sigaction current {};
        if (sigaction(signal, nullptr, &current) == 0 && current.sa_handler != SIG_DFL)
            sigaction(signal, &default_action, nullptr);
    }
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
}

namespace {

// What the child needs, all of it prepared before it starts: it shares the grader's memory until
// it runs its program (start_sharing_memory), so it calls only system calls (setuid and its kin
// as raw calls: glibc's would signal the grader's threads) and writes to nothing of the grader's.
struct ChildStart {
    const SpawnOptions* options = nullptr;
    int out_w = -1, obs_w = -1, ack_r = -1, err_w = -1, info_w = -1, filter_r = -1;  // the pipe ends as made
    pid_t grader = 0;
    std::vector<char*> const* argv = nullptr;
    std::vector<char*> const* environment = nullptr;
    std::string const* cwd = nullptr;
    std::vector<gid_t> const* groups = nullptr;
};

int start_child(void* argument)
{
    ChildStart const& start = *static_cast<ChildStart const*>(argument);
    SpawnOptions const& options = *start.options;
    // a session of its own (and so a process group: killing the group kills what it started,
    // unless that leaves the session, which a user of its own catches); move the pipe ends out
    // of the way, then lay out 0 stdin, 1+2 output, 3 observations, 4 the grader's commands,
    // 5 the exec-error report (close-on-exec), 6 bubblewrap's report, and close everything else
    setsid();
    int const out_w = fcntl(start.out_w, F_DUPFD, 10);
    int const obs_w = options.observation_pipe ? fcntl(start.obs_w, F_DUPFD, 10) : -1;
    int const ack_r = options.observation_pipe ? fcntl(start.ack_r, F_DUPFD, 10) : -1;
    int const err_w = fcntl(start.err_w, F_DUPFD, 10);
    int const info_w = options.bubblewrap ? fcntl(start.info_w, F_DUPFD, 10) : -1;
    int const filter_r = start.filter_r >= 0 ? fcntl(start.filter_r, F_DUPFD, 10) : -1;
    int passed[8];
    int const passing = int(std::min<std::size_t>(options.pass.size(), 8));
    for (int k = 0; k < passing; ++k)
        passed[k] = fcntl(options.pass[std::size_t(k)].first, F_DUPFD, 10);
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
    if (info_w >= 0)
        dup2(info_w, 6);
    int last = info_w >= 0 ? 6 : 5;
    for (int k = 0; k < passing; ++k) {
        int const target = options.pass[std::size_t(k)].second;
        dup2(passed[k], target);
        last = std::max(last, target);
    }
    if (filter_r >= 0) {
        dup2(filter_r, bubblewrap_seccomp_fd);
        last = std::max(last, bubblewrap_seccomp_fd);
    }
    for (int fd = info_w >= 0 ? 7 : 6; fd < last; ++fd) {  // what lies between: closed
        bool kept = filter_r >= 0 && fd == bubblewrap_seccomp_fd;
        for (int k = 0; k < passing; ++k)
            kept = kept || options.pass[std::size_t(k)].second == fd;
        if (!kept)
            close(fd);
    }
    close_inherited_descriptors(last + 1);

    every_signal_at_its_default();
    set_limit(RLIMIT_CORE, 0);
    if (options.limits.cpu_seconds > 0)
        set_limit(RLIMIT_CPU, rlim_t(options.limits.cpu_seconds + 0.999));
    if (options.limits.memory_bytes > 0)
        set_limit(RLIMIT_AS, options.limits.memory_bytes);
    if (options.limits.file_bytes > 0)
        set_limit(RLIMIT_FSIZE, options.limits.file_bytes);
    if (options.limits.processes > 0)
        set_limit(RLIMIT_NPROC, rlim_t(options.limits.processes));
    if (options.limits.open_files > 0)
        set_limit(RLIMIT_NOFILE, rlim_t(options.limits.open_files));
    if (options.user && (syscall(SYS_setgroups, start.groups->size(), start.groups->data()) != 0 ||
                         syscall(SYS_setgid, *options.user) != 0 || syscall(SYS_setuid, *options.user) != 0)) {
        int const e = -1000 - errno;  // the grader's failure, not the program's exit
        [[maybe_unused]] ssize_t written = write(5, &e, sizeof e);
        _exit(126);
    }
    // it dies with the grader, however the grader ends (killed by a batch's timeout, or by the
    // kernel for memory): set after the change of user, which clears it
    if (prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != start.grader)
        _exit(126);
    if (options.restriction && !options.bubblewrap)
        if (int const e = restrict_self(*options.restriction); e != 0) {
            int const report = -2000 - e;  // the grader's failure too
            [[maybe_unused]] ssize_t written = write(5, &report, sizeof report);
            _exit(126);
        }
    int e = 0;
    if (!start.cwd->empty() && chdir(start.cwd->c_str()) != 0) {
        e = -errno;  // negative: the working folder, not the program
    } else {
        execve((*start.argv)[0], start.argv->data(), start.environment->data());
        e = errno;
    }
    [[maybe_unused]] ssize_t written = write(5, &e, sizeof e);
    _exit(127);
}

// Starts `start(argument)` in a child that shares the grader's memory until it runs a program or
// exits (CLONE_VM | CLONE_VFORK, as posix_spawn does: no copy of the grader's page tables, and none
// of the copy-on-write faults that would follow in the grader), on a stack of its own, with every
// signal blocked (none of the grader's handlers runs in it); returns once it has. Its pid, or -1
// and errno.
pid_t start_sharing_memory(int (*start)(void*), void* argument)
{
    static constexpr std::size_t stack_size = 256 * 1024;
    void* const stack = mmap(nullptr, stack_size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_STACK, -1, 0);
    if (stack == MAP_FAILED)
        return -1;
    sigset_t every_signal, grader_mask;
    sigfillset(&every_signal);
    pthread_sigmask(SIG_SETMASK, &every_signal, &grader_mask);
    pid_t const pid = clone(start, static_cast<char*>(stack) + stack_size, CLONE_VM | CLONE_VFORK | SIGCHLD, argument);
    int const clone_error = errno;
    pthread_sigmask(SIG_SETMASK, &grader_mask, nullptr);
    munmap(stack, stack_size);
    errno = clone_error;
    return pid;
}

// What run_as_user's child does: it takes the user's group and effective uid (what it may touch
// and signal), with a real and saved uid that no process has (the user's with its top bit
// flipped): a process may signal or trace another only where its uid matches the other's real
// or saved one, so none of the user's processes can stop this one (a daemon that sends SIGSTOP
// to all it may would have stopped the sweep meant to kill it, and the grader's thread that
// waits for the sweep: for ever). Raw calls: glibc's would signal the grader's threads, with
// which it shares its memory. It leaves what the work returned in `result`, the one thing of
// the grader's it writes.
struct AsUser {
    unsigned user;
    int (*work)(const void*);
    const void* argument;
    int result = -1;
};

unsigned out_of_reach_of(unsigned user)
{
    unsigned const other = user ^ 0x80000000u;
    return other == unsigned(-1) ? other - 1 : other;  // -1 would mean "unchanged"
}

int start_as_user(void* argument)
{
    AsUser& as = *static_cast<AsUser*>(argument);
    unsigned const real = out_of_reach_of(as.user);
    if (syscall(SYS_setgroups, 0, nullptr) != 0 || syscall(SYS_setresgid, as.user, as.user, as.user) != 0 ||
        syscall(SYS_setresuid, real, as.user, real) != 0)
        _exit(1);
    as.result = as.work(as.argument);
    _exit(0);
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
    if (!options.server.empty())
        if (std::optional<Child> served = spawn_served(options))
            return std::move(*served);
    // a child that exits while the grader writes to it must not kill the grader: writes to its
    // pipes fail with EPIPE instead (the child gets the default back before exec)
    static bool const ignoring_sigpipe = std::signal(SIGPIPE, SIG_IGN) != SIG_ERR;
    (void)ignoring_sigpipe;

    // everything the child needs is prepared before it starts (ChildStart): it makes system calls only
    std::vector<std::string> argv = options.argv, environment = options.environment;
    std::vector<char*> argv_c = c_strings(argv), env_c = c_strings(environment);
    std::string const cwd = options.working_directory.string();
    std::vector<gid_t> const groups(options.groups.begin(), options.groups.end());  // prepared before the child starts

    Pipes pipes;
    if (!pipes.open(pipes.out) || !pipes.open(pipes.exec_error) ||
        (options.observation_pipe && (!pipes.open(pipes.obs) || !pipes.open(pipes.ack))) ||
        (options.bubblewrap && !pipes.open(pipes.info)))
        throw std::runtime_error(std::string("spawn: pipe: ") + std::strerror(errno));
    if (options.bubblewrap && options.restriction && (pipes.filter[0] = filter_file(*options.restriction)) < 0)
        throw std::runtime_error(std::string("spawn: the seccomp filter: ") + std::strerror(errno));
    int(&out_pipe)[2] = pipes.out, (&obs_pipe)[2] = pipes.obs, (&ack_pipe)[2] = pipes.ack,
       (&exec_error_pipe)[2] = pipes.exec_error, (&info_pipe)[2] = pipes.info;

    ChildStart start;
    start.options = &options;
    start.out_w = out_pipe[1];
    start.obs_w = obs_pipe[1];
    start.ack_r = ack_pipe[0];
    start.err_w = exec_error_pipe[1];
    start.info_w = info_pipe[1];
    start.filter_r = pipes.filter[0];
    start.grader = getpid();
    start.argv = &argv_c;
    start.environment = &env_c;
    start.cwd = &cwd;
    start.groups = &groups;
    pid_t const pid = start_sharing_memory(start_child, &start);
    if (pid < 0)
        throw std::runtime_error(std::string("spawn: clone: ") + std::strerror(errno));

    // the child's ends; ours are owned by the Child from here on
    pipes.close_end(out_pipe[1]);
    pipes.close_end(exec_error_pipe[1]);
    pipes.close_end(obs_pipe[1]);
    pipes.close_end(ack_pipe[0]);
    pipes.close_end(info_pipe[1]);
    Child child;
    child.pid_ = pid;
    child.bubblewrap_ = options.bubblewrap;
    child.after_exit_ = options.after_exit;
    child.out_fd_ = std::exchange(out_pipe[0], -1);
    child.obs_fd_ = std::exchange(obs_pipe[0], -1);
    child.ack_fd_ = std::exchange(ack_pipe[1], -1);
    child.info_fd_ = std::exchange(info_pipe[0], -1);
    if (child.ack_fd_ >= 0)  // the grader never blocks writing to a child that does not read
        fcntl(child.ack_fd_, F_SETFL, fcntl(child.ack_fd_, F_GETFL) | O_NONBLOCK);

    // returns once the program runs (the pipe closes at exec) or could not start
    int exec_errno = 0;
    ssize_t n;
    while ((n = read(exec_error_pipe[0], &exec_errno, sizeof exec_errno)) < 0 && errno == EINTR) {
    }
    if (n == sizeof exec_errno) {
        child.wait();
        if (exec_errno <= -2000)
            throw std::runtime_error("cannot confine " + options.argv[0] + " (Landlock, seccomp): " +
                                     std::strerror(-2000 - exec_errno));
        if (exec_errno <= -1000)
            throw std::runtime_error("cannot run " + options.argv[0] + " as user " + std::to_string(*options.user) +
                                     ": " + std::strerror(-1000 - exec_errno));
        if (exec_errno < 0)
            throw std::runtime_error("cannot enter the folder " + cwd + " to run " + options.argv[0] + ": " +
                                     std::strerror(-exec_errno));
        throw std::runtime_error("cannot run " + options.argv[0] + ": " + std::strerror(exec_errno));
    }
    return child;
}

int run_as_user(unsigned user, int (*work)(const void* argument), const void* argument)
{
    if (user == 0 || geteuid() != 0)  // never root's processes; and only root can become another
        return -1;
    AsUser as{user, work, argument};
    pid_t const pid = start_sharing_memory(start_as_user, &as);
    if (pid < 0)
        return -1;
    while (waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
    return as.result;
}

Child::Child(Child&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)), out_fd_(std::exchange(other.out_fd_, -1)),
      obs_fd_(std::exchange(other.obs_fd_, -1)), ack_fd_(std::exchange(other.ack_fd_, -1)),
      info_fd_(std::exchange(other.info_fd_, -1)), server_fd_(std::exchange(other.server_fd_, -1)),
      status_(other.status_), bubblewrap_(other.bubblewrap_),
      program_pid_(other.program_pid_), sandbox_init_pid_(other.sandbox_init_pid_), info_(std::move(other.info_)),
      after_exit_(std::move(other.after_exit_)),
      cpu_seconds_(other.cpu_seconds_), waiting_seconds_(other.waiting_seconds_)
{
}

Child::~Child()
{
    if (pid_ > 0 && !status_) {
        kill_group();
        wait();
    }
    for (int fd : {out_fd_, obs_fd_, ack_fd_, info_fd_, server_fd_})
        if (fd >= 0)
            close(fd);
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

// The parent of a process, from /proc/PID/stat ("pid (name) state ppid ..."), 0 when unknown.
pid_t parent_of(pid_t pid)
{
    char path[64], text[512];
    std::snprintf(path, sizeof path, "/proc/%d/stat", int(pid));
    int const fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return 0;
    ssize_t const n = read(fd, text, sizeof text - 1);
    close(fd);
    if (n <= 0)
        return 0;
    text[n] = 0;
    char const* after_name = std::strrchr(text, ')');
    int parent = 0;
    return after_name && std::sscanf(after_name + 1, " %*c %d", &parent) == 1 ? pid_t(parent) : 0;
}

// The first child of `parent`: from the kernel's list of its children where it keeps one
// (CONFIG_PROC_CHILDREN: one small file), else found among all the processes (a file of each).
pid_t child_of(pid_t parent)
{
    char path[64], text[64];
    std::snprintf(path, sizeof path, "/proc/%d/task/%d/children", int(parent), int(parent));
    if (int const fd = open(path, O_RDONLY | O_CLOEXEC); fd >= 0) {
        ssize_t const n = read(fd, text, sizeof text - 1);
        close(fd);
        text[std::max<ssize_t>(n, 0)] = 0;
        return pid_t(std::atoi(text));  // "PID PID ... " or nothing yet: 0
    }
    DIR* proc = opendir("/proc");
    if (!proc)
        return 0;
    pid_t found = 0;
    while (dirent* entry = readdir(proc)) {
        pid_t const pid = pid_t(std::atoi(entry->d_name));
        if (pid > 0 && parent_of(pid) == parent) {
            found = pid;
            break;
        }
    }
    closedir(proc);
    return found;
}

}  // namespace

void Child::reaped(int raw, const rusage& usage)
{
    cpu_seconds();  // the last reading, while bubblewrap's child may still be there to read
    status_ = decode(raw, usage, bubblewrap_);
    if (!bubblewrap_)
        cpu_seconds_ = status_->cpu_seconds;  // exact, from the kernel's accounting of the reaped child
    if (server_fd_ >= 0)  // its server reaped it, and killed its group then: the pid may be another's now
        return;
    kill(-pid_, SIGKILL);  // whatever it left behind in its group
    if (after_exit_)
        after_exit_(pid_);  // and elsewhere, where its sandbox knows how to find it
}

std::optional<ExitStatus> Child::try_wait()
{
    if (status_)
        return status_;
    if (server_fd_ >= 0)
        return served_status(0);
    int raw = 0;
    rusage usage{};
    if (wait4(pid_, &raw, WNOHANG, &usage) == pid_)
        reaped(raw, usage);
    return status_;
}

ExitStatus Child::wait()
{
    while (!status_ && server_fd_ >= 0)
        served_status(-1);
    while (!status_) {
        int raw = 0;
        rusage usage{};
        pid_t const r = wait4(pid_, &raw, 0, &usage);
        if (r == pid_)
            reaped(raw, usage);
        else if (r < 0 && errno != EINTR)
            status_ = ExitStatus{true, SIGKILL, 0};
    }
    return *status_;
}

bool Child::run_only_on(int cpu)
{
    pid_t const program = program_pid();
    if (program <= 0 || status_)
        return false;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpu, &one);
    std::vector<pid_t> moved;
    // a thread started while the others moved (by one not moved yet) is found by the next pass
    for (int pass = 0; pass < 4; ++pass) {
        DIR* const tasks = opendir(("/proc/" + std::to_string(program) + "/task").c_str());
        if (!tasks)
            return false;
        bool found = false, all = true;
        while (dirent const* entry = readdir(tasks)) {
            pid_t const thread = pid_t(std::atoi(entry->d_name));
            if (thread <= 0 || std::find(moved.begin(), moved.end(), thread) != moved.end())
                continue;
            found = true;
            if (sched_setaffinity(thread, sizeof one, &one) == 0 || errno == ESRCH)  // or it has just ended
                moved.push_back(thread);
            else
                all = false;
        }
        closedir(tasks);
        if (!all)
            return false;
        if (!found)
            return true;
    }
    return false;
}

pid_t Child::program_pid()
{
    if (program_pid_ > 0 || status_)
        return program_pid_;
    if (!bubblewrap_)
        return program_pid_ = pid_;
    if (sandbox_init_pid_ == 0 && info_fd_ >= 0) {
        // bubblewrap writes {"child-pid": N, ...} once its namespaces are made: N runs the sandbox,
        // and its child the program. The pipe stays open until the child is gone: bubblewrap
        // writes the rest later, and a closed pipe would kill it (SIGPIPE).
        char text[256];
        pollfd ready{info_fd_, POLLIN, 0};
        while (poll(&ready, 1, 0) == 1 && (ready.revents & POLLIN) && info_.size() < 4096) {
            ssize_t const n = read(info_fd_, text, sizeof text);
            if (n <= 0)
                break;
            info_.append(text, std::size_t(n));
        }
        if (auto const key = info_.find("\"child-pid\":"); key != std::string::npos)
            sandbox_init_pid_ = pid_t(std::atoi(info_.c_str() + key + 12));
    }
    if (sandbox_init_pid_ > 0)
        program_pid_ = child_of(sandbox_init_pid_);
    return program_pid_;
}

double Child::cpu_seconds()
{
    if (status_)
        return cpu_seconds_;
    clockid_t clock;
    timespec t{};
    if (pid_t const program = program_pid();
        program > 0 && clock_getcpuclockid(program, &clock) == 0 && clock_gettime(clock, &t) == 0)
        cpu_seconds_ = double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
    return cpu_seconds_;
}

namespace {

// The second field of a schedstat file: the time its task waited on a run queue, or -1.
double waiting_in(const char* path)
{
    char text[128];
    int const fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return -1;
    ssize_t const n = read(fd, text, sizeof text - 1);
    close(fd);
    unsigned long long running = 0, waiting = 0;
    if (n <= 0 || (text[n] = 0, std::sscanf(text, "%llu %llu", &running, &waiting) != 2))
        return -1;
    return double(waiting) * 1e-9;
}

}  // namespace

double Child::waiting_seconds()
{
    if (status_)
        return waiting_seconds_;
    // /proc/PID/schedstat: time on the CPU, time waiting on a run queue (ns), time slices
    if (pid_t const program = program_pid(); program > 0) {
        char path[64];
        std::snprintf(path, sizeof path, "/proc/%d/schedstat", int(program));
        if (double const waiting = waiting_in(path); waiting >= 0)
            waiting_seconds_ = waiting;
    }
    return waiting_seconds_;
}

double this_thread_waiting_seconds() { return std::max(0.0, waiting_in("/proc/thread-self/schedstat")); }

void Child::kill_group()
{
    if (pid_ > 0 && !status_ && server_fd_ >= 0) {
        // its server kills it, which has not reaped it: once reaped, its pid may be another's, and
        // the grader may not know yet (red team 47)
        char const kill_it = 'k';
        send(server_fd_, &kill_it, 1, MSG_DONTWAIT | MSG_NOSIGNAL);
    } else if (pid_ > 0 && !status_) {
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
    auto const limit = [&] { return wall_seconds + (options.more_wall_seconds ? options.more_wall_seconds() : 0.0); };
    for (;;) {  // until it exits: one that closes its output and lives on is still held to wall_seconds
        double const left = limit() - seconds_since(start);
        if (left <= 0) {
            result.timed_out = true;
            child.kill_group();
            break;
        }
        if (!open && child.try_wait())
            break;
        pollfd p{open ? child.output_fd() : -1, POLLIN, 0};
        int const wait_ms = options.more_wall_seconds ? std::min(int(left * 1000) + 1, 1000) : int(left * 1000) + 1;
        int const ready = poll(&p, 1, open ? wait_ms : 2);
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

std::vector<std::string> without_variables(std::vector<std::string> environment, const std::string& prefix)
{
    environment.erase(std::remove_if(environment.begin(), environment.end(),
                                     [&](const std::string& v) { return v.rfind(prefix, 0) == 0; }),
                      environment.end());
    return environment;
}

void set_variable(std::vector<std::string>& environment, const std::string& name, const std::string& value)
{
    environment = without_variables(std::move(environment), name + "=");
    environment.push_back(name + "=" + value);
}

}  // namespace grader
