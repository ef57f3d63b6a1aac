// Child processes: output captured, limits enforced, the way they ended described.
#include "process/process.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>

#include <unistd.h>

namespace grader {
namespace {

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

TEST(Process, AHangIsKilledAtTheWallClockLimitWithItsChildren)
{
    CommandResult const r = run_command(shell("sleep 30 & sleep 30"), 0.3, 1024);
    EXPECT_TRUE(r.timed_out);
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

TEST(Process, TheChildGetsTheDefaultSigpipe)
{
    CommandResult const r = run_command(shell("grep SigIgn /proc/self/status"), 10, 1024);
    unsigned long ignored = std::stoul(r.output.substr(r.output.find(':') + 1), nullptr, 16);
    EXPECT_EQ(ignored & (1ul << (SIGPIPE - 1)), 0u) << r.output;
}

}  // namespace
}  // namespace grader
