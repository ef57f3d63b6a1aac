// Child processes with resource limits, their output captured through pipes.
// Used by the build stage (the compiler) and the run stage (the student's test program).
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/types.h>

namespace grader {

struct PreparedRestriction;

// Limits applied to the child with setrlimit before it starts.
struct ProcessLimits {
    double cpu_seconds = 0;         // RLIMIT_CPU, 0 for none
    std::size_t memory_bytes = 0;   // RLIMIT_AS, 0 for none
    std::size_t file_bytes = 0;     // RLIMIT_FSIZE, 0 for none
    int processes = 0;              // RLIMIT_NPROC, 0 for none (counted per user: set it with a user of its own)
    int open_files = 0;             // RLIMIT_NOFILE, 0 for the grader's (each open file may hold file_bytes unseen)
};

struct SpawnOptions {
    std::vector<std::string> argv;           // argv[0] is the program's path
    std::filesystem::path working_directory; // empty: the parent's
    std::vector<std::string> environment;    // "NAME=value"; the child gets only these
    ProcessLimits limits;
    bool observation_pipe = false;           // give the child a pipe on file descriptor 3 (to write)
                                             // and one on 4 (to read the grader's acknowledgements)
    std::optional<unsigned> user;            // run as this uid and gid (the grader must be root)
    std::vector<unsigned> groups;            // and these supplementary groups, with `user`
    std::shared_ptr<const PreparedRestriction> restriction;  // what it forbids itself before exec
                                                             // (self_restriction.hpp), or nothing; with
                                                             // `bubblewrap`, the seccomp filter alone, handed
                                                             // to bubblewrap on bubblewrap_seccomp_fd
    std::function<void(int pid)> after_exit; // run by the grader once the child (that pid) is reaped (a sandbox's sweep)
    // run_command: seconds added to its wall-clock limit, asked again as it runs (grader batch: the
    // time a submission's grader waited for another's turn)
    std::function<double()> more_wall_seconds;
    std::vector<std::pair<int, int>> pass;   // (a descriptor of the grader's, the number the child gets it as),
                                             // numbers 3 and 4 without observation_pipe, else 7 and up
    bool bubblewrap = false;                 // argv runs bubblewrap: it reports a signal n as the exit
                                             // code 128 + n, and the program's own pid on a pipe of its
                                             // own (--info-fd 6), so that the grader can read its CPU time
    // A server of runs of argv[0] (probes/run_server.hpp, a Unix socket): the program forked from
    // it, loaded already, rather than started; started as without it where the server cannot (none
    // there, gone, another program's). Only a program of the grader's own, unconfined (no user, no
    // restriction, no bubblewrap), with the observation pipe and nothing else passed.
    std::filesystem::path server;
};

// The descriptor on which a child that runs bubblewrap gets its restriction's seccomp filter
// (`--seccomp 9`: bubblewrap loads it just before it runs the program).
inline constexpr int bubblewrap_seccomp_fd = 9;

// How a child ended, as seen from outside.
struct ExitStatus {
    bool signaled = false;
    int code = 0;     // exit code, or the signal number when signaled
    double cpu_seconds = 0;
    std::string describe() const;  // "exited with code 1", "killed by SIGSEGV (segmentation fault)"
};

// A running child in its own process group, with one pipe for its stdout and stderr together
// and (optionally) one for observations. Killing it kills the whole group. The destructor kills and reaps.
class Child {
public:
    static Child spawn(const SpawnOptions& options);  // throws std::runtime_error
    Child(Child&& other) noexcept;
    Child& operator=(Child&&) = delete;
    ~Child();

    pid_t pid() const { return pid_; }
    bool served() const { return server_fd_ >= 0; }  // forked by a server of runs (SpawnOptions::server)
    int output_fd() const { return out_fd_; }
    int observation_fd() const { return obs_fd_; }
    int command_fd() const { return ack_fd_; }  // the child's file descriptor 4, for the grader to write

    // The CPU time the program has used so far, all its threads together, read from the kernel
    // (under bubblewrap, the program's, not bubblewrap's); and how long its main thread has waited
    // for a CPU while it could run (0 where the kernel does not say). The last reading once it ended.
    double cpu_seconds();
    double waiting_seconds();
    pid_t program_pid();  // the process that runs argv's program (bubblewrap's child), 0 until known
    // Every thread of the program on this CPU only, from now on (a timed program, once it waits for
    // its blocks); false when some could not be moved.
    bool run_only_on(int cpu);

    std::optional<ExitStatus> try_wait();  // non-blocking
    ExitStatus wait();
    void kill_group();

private:
    Child() = default;
    static std::optional<Child> spawn_served(const SpawnOptions& options);  // process/served_child.cpp
    std::optional<ExitStatus> served_status(int timeout_ms);
    void reaped(int raw, const rusage& usage);
    pid_t pid_ = -1;
    int out_fd_ = -1, obs_fd_ = -1, ack_fd_ = -1, info_fd_ = -1;
    int server_fd_ = -1;  // a served child's connection to its server, which reaps it
    std::optional<ExitStatus> status_;
    bool bubblewrap_ = false;
    pid_t program_pid_ = 0, sandbox_init_pid_ = 0;
    std::string info_;  // what bubblewrap wrote on its pipe so far
    std::function<void(int)> after_exit_;
    double cpu_seconds_ = 0, waiting_seconds_ = 0;
};

// Runs a command to completion: output captured up to output_cap bytes (the rest is dropped,
// and the child killed), killed after wall_seconds.
struct CommandResult {
    ExitStatus status;
    bool timed_out = false;
    bool output_truncated = false;
    std::string output;  // stdout and stderr, interleaved
    double wall_seconds = 0;
    bool succeeded() const { return !timed_out && !status.signaled && status.code == 0; }
};
CommandResult run_command(const SpawnOptions& options, double wall_seconds, std::size_t output_cap);

// Runs `work(argument)` in a child process that has become `user` as far as what it may touch
// and signal goes (its effective uid and its gid, no other group; its real and saved uid one that
// no process has, so that none of the user's own can signal or trace it, until it runs a program:
// exec makes the saved uid the effective one), waits for it, and returns what `work` returned (-1
// where it could not start or become the user; for user 0, or where the grader is not root,
// nothing runs). The child shares the grader's memory, as a spawned one does until it runs its
// program (no copy of the grader's page tables: a sweep after every confined run costs no
// copy-on-write faults), so `work` makes system calls only, writes to nothing of the grader's,
// and runs with every signal blocked.
int run_as_user(unsigned user, int (*work)(const void* argument), const void* argument);
// In such a child, before it runs a program: every signal the grader handles or ignores back to
// its default, then none blocked (the program starts as from a shell).
void every_signal_at_its_default();

// The environment the parent passes to children it runs: PATH, HOME, LANG=C.UTF-8 and the
// variables named in keep (when set).
std::vector<std::string> minimal_environment(const std::vector<std::string>& keep = {});
// The environment without the variables whose "NAME=value" begins with `prefix` ("LD_AUDIT=",
// "MESA_SHADER_CACHE_"); with NAME set to value, once.
std::vector<std::string> without_variables(std::vector<std::string> environment, const std::string& prefix);
void set_variable(std::vector<std::string>& environment, const std::string& name, const std::string& value);

// A variable for the environment of a program whose time is not measured: its malloc's heap in
// transparent huge pages (glibc's tunable), half the page faults of a program that allocates much
// (LLVM compiling shaders, the grader reading observations), and grown 16 MiB at a time (top_pad:
// the kernel gives huge pages only to whole 2 MiB pieces of it, and glibc's default of 128 KiB
// makes few of them; a fifth to a third fewer faults again). Never a timed program's: a huge
// page's fault may wait for the kernel to compact memory, time that is not the program's work.
inline constexpr char const* malloc_in_huge_pages = "GLIBC_TUNABLES=glibc.malloc.hugetlb=1:glibc.malloc.top_pad=16777216";
// The same for an untimed GL program, all its threads in malloc's one arena (arena_max=1):
// llvmpipe's threads would each get a heap of their own, each in huge pages, and each a 2 MiB
// page zeroed for the few KB a thread allocates (phong's program: a tenth of its CPU time).
inline constexpr char const* one_heap_in_huge_pages =
    "GLIBC_TUNABLES=glibc.malloc.hugetlb=1:glibc.malloc.top_pad=16777216:glibc.malloc.arena_max=1";

// How long the calling thread has waited for a CPU while it could run (0 where the kernel does not
// say): a grader starved by a busy machine reads its children's pipes late, and they wait for it.
double this_thread_waiting_seconds();

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start);

}  // namespace grader
