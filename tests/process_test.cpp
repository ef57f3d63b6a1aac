// Child processes: output captured, limits enforced, the way they ended described.
#include "process/process.hpp"
#include "run/live_processes.hpp"
#include "run/run_test_program.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/syscall.h>
#include <sys/wait.h>
#include <sched.h>
#include <unistd.h>

namespace grader {
namespace {

namespace fs = std::filesystem;

SpawnOptions shell(const std::string& script)
{
    SpawnOptions options;
    options.argv = {"/bin/sh", "-c", script};
    options.environment = minimal_environment();
    return options;
}

TEST(Process, CapturesStdoutAndStderrAndTheExitCode)
{
    CommandResult const r = run_command(shell("echo out; echo err >&2; exit 3"), 10, 1024);
    EXPECT_EQ(r.output, "out\nerr\n");
    EXPECT_FALSE(r.status.signaled);
    EXPECT_EQ(r.status.code, 3);
    EXPECT_EQ(r.status.describe(), "exited with code 3");
    EXPECT_FALSE(r.succeeded());
}

// A timed program starts on any CPU, and is moved to the one it is timed on once it waits for its
// blocks (run/timed_comparison.hpp): every thread of it, as the kernel then says.
TEST(Process, AChildMovedToOneCPURunsThereOnly)
{
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    ASSERT_EQ(sched_getaffinity(0, sizeof allowed, &allowed), 0);
    int last = -1;
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
        if (CPU_ISSET(cpu, &allowed))
            last = cpu;
    Child child = Child::spawn(shell("sleep 30"));
    ASSERT_TRUE(child.run_only_on(last));
    std::ifstream status("/proc/" + std::to_string(child.program_pid()) + "/status");
    std::string line, cpus;
    while (std::getline(status, line))
        if (line.rfind("Cpus_allowed_list:", 0) == 0)
            cpus = line.substr(line.find_first_not_of(" \t", 18));
    EXPECT_EQ(cpus, std::to_string(last));
    child.kill_group();
    child.wait();
    EXPECT_FALSE(child.run_only_on(last)) << "an ended child is moved nowhere";
}

TEST(Process, AHangIsKilledAtTheWallClockLimitWithItsChildren)
{
    CommandResult const r = run_command(shell("sleep 30 & sleep 30"), 0.3, 1024);
    EXPECT_TRUE(r.timed_out);
    EXPECT_LT(r.wall_seconds, 5);
}

TEST(Process, AChildThatClosesItsOutputIsStillKilledAtTheWallClockLimit)
{
    CommandResult const r = run_command(shell("echo before; exec >&- 2>&-; sleep 30"), 0.5, 1024);
    EXPECT_TRUE(r.timed_out);
    EXPECT_EQ(r.output, "before\n");
    EXPECT_LT(r.wall_seconds, 5);
}

TEST(Process, OutputBeyondTheCapIsCutAndTheChildStopped)
{
    CommandResult const r = run_command(shell("yes"), 10, 1000);
    EXPECT_TRUE(r.output_truncated);
    EXPECT_EQ(r.output.size(), 1000u);
    EXPECT_LT(r.wall_seconds, 5);
}

TEST(Process, TheMemoryLimitHolds)
{
    SpawnOptions options = shell("head -c 300000000 /dev/zero | tr '\\0' x > /dev/null; x=$(head -c 200000000 /dev/zero | tr '\\0' x); echo survived");
    options.limits.memory_bytes = std::size_t(64) << 20;
    CommandResult const r = run_command(options, 30, 4096);
    EXPECT_EQ(r.output.find("survived"), std::string::npos) << r.output;
}

TEST(Process, ASignalIsNamed)
{
    CommandResult const r = run_command(shell("kill -SEGV $$"), 10, 1024);
    EXPECT_TRUE(r.status.signaled);
    EXPECT_EQ(r.status.code, SIGSEGV);
    EXPECT_EQ(r.status.describe().rfind("killed by SIGSEGV", 0), 0u) << r.status.describe();
}

TEST(Process, AProgramThatCannotStartIsAnErrorThatSaysWhy)
{
    SpawnOptions options;
    options.argv = {"/nonexistent/program"};
    try {
        Child::spawn(options);
        ADD_FAILURE() << "no error";
    } catch (std::runtime_error const& e) {
        EXPECT_EQ(std::string(e.what()).rfind("cannot run /nonexistent/program", 0), 0u) << e.what();
    }
    options.argv = {"/bin/true"};
    options.working_directory = "/nonexistent/folder";
    try {
        Child::spawn(options);
        ADD_FAILURE() << "no error";
    } catch (std::runtime_error const& e) {
        EXPECT_EQ(std::string(e.what()).rfind("cannot enter the folder /nonexistent/folder", 0), 0u) << e.what();
    }
}

TEST(Process, TheChildGetsOnlyTheGivenEnvironmentAndNoOtherDescriptors)
{
    ::setenv("GRADER_SECRET", "x", 1);
    CommandResult const r = run_command(shell("echo \"[$GRADER_SECRET]\"; ls /proc/self/fd | wc -l"), 10, 1024);
    EXPECT_EQ(r.output.substr(0, 3), "[]\n") << r.output;
    // 0, 1, 2 and the descriptor ls opens to read the folder
    EXPECT_EQ(std::stoi(r.output.substr(3)), 4) << r.output;
}

TEST(Process, WritingToAChildThatExitedDoesNotKillTheParent)
{
    SpawnOptions options = shell("exit 0");
    options.observation_pipe = true;
    Child child = Child::spawn(options);
    child.wait();
    char const byte = 1;
    EXPECT_EQ(::write(child.command_fd(), &byte, 1), -1) << "EPIPE, not SIGPIPE";
    EXPECT_EQ(errno, EPIPE);
}

// The child starts with every signal at its default and none blocked, whatever the grader's
// thread ignores, handles or blocks (it shares the grader's memory until exec: a handler of the
// grader's must never run in it). /proc/self/status: SigIgn, SigCgt, SigBlk as hexadecimal masks.
TEST(Process, TheChildGetsEverySignalAtItsDefaultAndNoneBlocked)
{
    struct sigaction handled {};
    handled.sa_handler = [](int) {};
    struct sigaction was_usr1 {};
    sigaction(SIGUSR1, &handled, &was_usr1);
    std::signal(SIGHUP, SIG_IGN);
    sigset_t blocked, was_blocked;
    sigemptyset(&blocked);
    sigaddset(&blocked, SIGUSR2);
    pthread_sigmask(SIG_BLOCK, &blocked, &was_blocked);
    CommandResult const r = run_command(shell("grep -E '^Sig(Ign|Cgt|Blk)' /proc/self/status"), 10, 1024);
    struct sigaction after {};
    sigaction(SIGUSR1, nullptr, &after);
    sigset_t blocked_after;
    pthread_sigmask(SIG_SETMASK, &was_blocked, &blocked_after);
    std::signal(SIGHUP, SIG_DFL);
    sigaction(SIGUSR1, &was_usr1, nullptr);
    EXPECT_EQ(after.sa_handler, handled.sa_handler) << "the grader keeps its own handler";
    EXPECT_TRUE(sigismember(&blocked_after, SIGUSR2)) << "and its own mask";
    for (std::string const line : {"SigIgn", "SigBlk"}) {
        std::size_t const at = r.output.find(line + ":");
        ASSERT_NE(at, std::string::npos) << r.output;
        EXPECT_EQ(std::stoul(r.output.substr(at + line.size() + 1), nullptr, 16), 0u) << line << " (SIGPIPE, SIGHUP, SIGUSR2)\n" << r.output;
    }
}

// A sweep's child (run_as_user) becomes the user and returns what its work returned; it shares
// the grader's memory, and the grader's threads keep their own ids (glibc's setuid calls, made
// there, would change every thread of the grader's). Never as root's processes.
TEST(Process, WorkAsAUserRunsAsThatUserAndTheGradersThreadsKeepTheirIds)
{
    if (geteuid() != 0)
        GTEST_SKIP() << "root only (becoming another user)";
    std::atomic<bool> stop{false};
    std::atomic<long> other_thread_uid{-1};
    std::thread other([&] {
        while (!stop)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        other_thread_uid = long(syscall(SYS_getuid));
    });
    int const uid = run_as_user(65534, [](const void*) { return int(syscall(SYS_geteuid)); }, nullptr);
    int const real = run_as_user(65534, [](const void*) { return int(syscall(SYS_getuid)); }, nullptr);
    int const gid = run_as_user(65534, [](const void*) { return int(syscall(SYS_getgid)); }, nullptr);
    int const groups = run_as_user(65534, [](const void*) { return int(syscall(SYS_getgroups, 0, nullptr)); }, nullptr);
    stop = true;
    other.join();
    EXPECT_EQ(uid, 65534);
    EXPECT_NE(real, 65534) << "its real uid is no process's";
    EXPECT_NE(real, 0);
    EXPECT_EQ(gid, 65534);
    EXPECT_EQ(groups, 0) << "no supplementary group";
    EXPECT_EQ(syscall(SYS_getuid), 0) << "this thread is root still";
    EXPECT_EQ(other_thread_uid, 0) << "and so is every other thread of the grader's";
    EXPECT_EQ(run_as_user(0, [](const void*) { return 7; }, nullptr), -1) << "nothing runs as root";
}

// A process of the user's that sends SIGSTOP to every process it may does not stop the sweep
// meant to kill it (run_as_user's child: its real and saved uid are no process's), and the
// grader's thread that waits for the sweep returns. With the child the user's through and
// through, a round stopped it, and the grading hung. The rounds run in a process of their own.
TEST(Process, AProcessThatStopsAllItMayCannotStopTheSweepMeantToKillIt)
{
    if (geteuid() != 0)
        GTEST_SKIP() << "root only (becoming another user)";
    unsigned const user = 0x7abc0001u + unsigned(getpid() % 1000);  // no account's
    pid_t const rounds = fork();
    if (rounds == 0) {
        for (int round = 0; round < 40; ++round) {
            SpawnOptions daemon = shell("while :; do kill -STOP -1; done");
            daemon.user = user;
            Child child = Child::spawn(daemon);
            usleep(3000);  // it spins
            run_as_user(user, [](const void*) { return kill(-1, SIGKILL); }, nullptr);
            if (!child.wait().signaled)
                _exit(2);
        }
        _exit(0);
    }
    ASSERT_GT(rounds, 0);
    int status = 0;
    bool ended = false;
    for (int waited = 0; waited < 3000 && !ended; ++waited) {
        ended = waitpid(rounds, &status, WNOHANG) == rounds;
        if (!ended)
            usleep(10000);
    }
    if (!ended) {  // a sweep stopped: its rounds, then every process of the user's, by pid, as root
        kill(rounds, SIGKILL);
        waitpid(rounds, &status, 0);
        for (LiveProcess const& process : live_processes_of_users(user, 1))
            kill(process.pid, SIGKILL);
    }
    EXPECT_TRUE(ended) << "a sweep's child was stopped by the process it was meant to kill";
    EXPECT_TRUE(ended && WIFEXITED(status) && WEXITSTATUS(status) == 0) << "every round's daemon was killed";
}

}  // namespace
}  // namespace grader

namespace grader {
namespace {

// A test's time: its CPU time against the limit; a program that does not use its CPU (it sleeps)
// is stopped after twice the limit and a second of its own time; one the machine starves (its
// waits for a CPU taken out of its own time) only at the wall-clock bound, and then run again.
TEST(Limits, ATestIsJudgedOnItsCpuTimeAndABusyMachineIsNotTheProgramsFault)
{
    TimeBounds const bounds = TimeBounds::of(1);
    EXPECT_EQ(bounds.exceeded(0.5, 0.6, 0.6), TimeBounds::Exceeded::none);
    EXPECT_EQ(bounds.exceeded(1.01, 1.1, 1.1), TimeBounds::Exceeded::cpu) << "an endless loop";
    EXPECT_EQ(bounds.exceeded(0.01, 3.5, 3.5), TimeBounds::Exceeded::own) << "asleep: its time was its own";
    EXPECT_EQ(bounds.exceeded(0.4, 1.0, 12.0), TimeBounds::Exceeded::none) << "starved, within the wall-clock bound";
    EXPECT_EQ(bounds.exceeded(0.4, 1.0, 16.0), TimeBounds::Exceeded::wall) << "starved beyond it: run again";
    EXPECT_EQ(bounds.exceeded(1.5, 1.0, 16.0), TimeBounds::Exceeded::cpu) << "the CPU limit comes first";
}

// A program that loops before its first test ends: where the first test has a limit of its own
// (a GLSL exercise's compile_shaders, which compiles the shaders), the message names that limit,
// not the limit per test it was not held to.
TEST(Limits, TheFirstTestsOwnLimitIsTheOneNamed)
{
    fs::path const folder = fs::temp_directory_path() / ("grader-first-test-" + std::to_string(getpid()));
    fs::create_directories(folder);
    fs::path const program = folder / "spin";
    std::ofstream(program) << "#!/bin/sh\nwhile :; do :; done\n";
    fs::permissions(program, fs::perms::owner_all);
    Limits limits;
    limits.time_s = 0.3;
    RunOptions shaders_first;
    shaders_first.first_test_seconds = 0.6;
    std::string const own = run_test_program(program, {"compile_shaders", "render"}, limits, shaders_first).tests.at("compile_shaders").reason;
    EXPECT_NE(own.find("used more than 0.6 s of CPU time (the first test's limit, which includes compiling the shaders)"),
              std::string::npos) << own;
    std::string const usual = run_test_program(program, {"first", "second"}, limits).tests.at("first").reason;
    EXPECT_NE(usual.find("used more than 0.3 s of CPU time (the time limit per test)"), std::string::npos) << usual;
    fs::remove_all(folder);
}

// What a child used, as the kernel counts it: its CPU time grows with its work, not with its sleep.
TEST(Process, TheCpuTimeOfAChildIsItsWork)
{
    SpawnOptions options;
    options.argv = {"/bin/sh", "-c", "sleep 0.3; i=0; while [ $i -lt 200000 ]; do i=$((i+1)); done"};
    options.environment = minimal_environment();
    Child child = Child::spawn(options);
    usleep(200000);
    double const asleep = child.cpu_seconds();
    child.wait();
    EXPECT_LT(asleep, 0.05) << "asleep, it used no CPU";
    EXPECT_GT(child.cpu_seconds(), 0.05) << "counting, it did";
}

}  // namespace
}  // namespace grader

namespace grader {
namespace {

// llvmpipe compiles a program's shaders without LLVM's optimisation passes where the frames are
// not timed (every untimed test program), and with them where they are (a speed test, a chart);
// a GALLIVM_PERF of the grader's own goes through to both, as it is.
TEST(GraphicsEnvironment, ShadersCompileQuicklyButWhereFramesAreTimed)
{
    auto const has = [](const std::vector<std::string>& environment, const std::string& variable) {
        return std::find(environment.begin(), environment.end(), variable) != environment.end();
    };
    char const* const before = std::getenv("GALLIVM_PERF");
    std::string const kept = before ? before : "";
    unsetenv("GALLIVM_PERF");
    std::vector<std::string> const untimed = graphics_environment();
    EXPECT_TRUE(has(untimed, "GALLIVM_PERF=nopt"));
    EXPECT_TRUE(has(untimed, "MESA_SHADER_CACHE_DISABLE=true"));
    EXPECT_TRUE(has(untimed, one_heap_in_huge_pages));
    EXPECT_TRUE(has(untimed, "LP_NATIVE_VECTOR_WIDTH=128") || std::getenv("LP_NATIVE_VECTOR_WIDTH"));
    std::vector<std::string> const timed = timed_graphics_environment(untimed);
    EXPECT_FALSE(has(timed, "LP_NATIVE_VECTOR_WIDTH=128")) << "a timed frame as wide as the driver makes it";
    EXPECT_FALSE(has(timed, "GALLIVM_PERF=nopt"));
    EXPECT_TRUE(has(timed, "MESA_SHADER_CACHE_DISABLE=true"));
    EXPECT_FALSE(has(timed, one_heap_in_huge_pages)) << "a timed program's pages as by default";
    EXPECT_TRUE(std::none_of(timed.begin(), timed.end(), [](const std::string& v) { return v.rfind("GLIBC_TUNABLES=", 0) == 0; }))
        << "a timed program's malloc as by default";
    setenv("GALLIVM_PERF", "nopt,brilinear", 1);
    EXPECT_TRUE(has(graphics_environment(), "GALLIVM_PERF=nopt,brilinear"));
    EXPECT_FALSE(has(graphics_environment(), "GALLIVM_PERF=nopt"));
    EXPECT_TRUE(has(timed_graphics_environment(graphics_environment()), "GALLIVM_PERF=nopt,brilinear"));
    if (before)
        setenv("GALLIVM_PERF", kept.c_str(), 1);
    else
        unsetenv("GALLIVM_PERF");
}

// An untimed GL program's malloc asks for transparent huge pages (its heap's mappings eligible):
// the tunable is one this glibc knows, spelt as it reads it. A shell that holds 6 MB stands for it.
TEST(GraphicsEnvironment, AnUntimedProgramsHeapIsInHugePages)
{
    std::ifstream mode_file("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string mode;
    std::getline(mode_file, mode);
    if (mode.find("[never]") != std::string::npos || mode.empty())
        GTEST_SKIP() << "this kernel gives no transparent huge page: " << mode;
    SpawnOptions options = shell("x=$(head -c 6000000 /dev/zero | tr '\\0' a); grep -c 'THPeligible: *1' /proc/$$/smaps");
    std::vector<std::string> const environment = graphics_environment();
    options.environment.insert(options.environment.end(), environment.begin(), environment.end());
    CommandResult const r = run_command(options, 10, 1024);
    ASSERT_FALSE(r.output.empty());
    EXPECT_GT(std::stoi(r.output), 0) << r.output;
}

// The tunables as glibc read them (a misspelt one is ignored without a word): the heap in huge
// pages, and grown 16 MiB at a time, so that whole 2 MiB pieces of it are there to be huge pages;
// one arena for all the threads (llvmpipe's would each zero a huge page of a heap of their own).
TEST(GraphicsEnvironment, AnUntimedProgramsHeapGrowsInWholeHugePages)
{
    SpawnOptions options = shell("/lib64/ld-linux-x86-64.so.2 --list-tunables");
    std::vector<std::string> const environment = graphics_environment();
    options.environment.insert(options.environment.end(), environment.begin(), environment.end());
    CommandResult const r = run_command(options, 10, 1 << 16);
    EXPECT_NE(r.output.find("glibc.malloc.hugetlb: 0x1 "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("glibc.malloc.top_pad: 0x1000000 "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("glibc.malloc.arena_max: 0x1 "), std::string::npos) << r.output;
}

}  // namespace
}  // namespace grader
