#include "files/temporary_folder.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace grader {
namespace {

namespace fs = std::filesystem;

void backdate(const fs::path& folder)
{
    fs::last_write_time(folder, fs::file_time_type::clock::now() - std::chrono::minutes(5));
}

// A process that makes a TemporaryFolder, says its path, then waits on `hold` (if given) or is
// killed outright, as a grader at its timeout is: its destructor never runs.
struct Owner {
    pid_t pid = -1;
    fs::path folder;
    int release = -1;
};

Owner owner(const std::string& prefix, bool stays)
{
    int path_pipe[2], hold_pipe[2];
    if (pipe(path_pipe) != 0 || pipe(hold_pipe) != 0)
        std::abort();
    Owner o;
    o.pid = fork();
    if (o.pid == 0) {
        close(path_pipe[0]);
        close(hold_pipe[1]);
        TemporaryFolder const folder(prefix);
        std::string const path = folder.path().string() + "\n";
        [[maybe_unused]] ssize_t const w = write(path_pipe[1], path.data(), path.size());
        if (stays) {
            char c;
            [[maybe_unused]] ssize_t const r = read(hold_pipe[0], &c, 1);
        }
        raise(SIGKILL);
    }
    close(path_pipe[1]);
    close(hold_pipe[0]);
    std::string path;
    for (char c; read(path_pipe[0], &c, 1) == 1 && c != '\n';)
        path += c;
    close(path_pipe[0]);
    o.folder = path;
    o.release = hold_pipe[1];
    if (!stays)
        waitpid(o.pid, nullptr, 0);
    return o;
}

TEST(TemporaryFolder, AFolderLeftByAKilledGraderIsRemovedAndNoOtherIs)
{
    fs::path const root = fs::temp_directory_path() / ("temporary-folder-test-" + std::to_string(getpid()));
    fs::create_directories(root);
    char const* previous = std::getenv("TMPDIR");
    std::string const kept_tmpdir = previous ? previous : "";
    setenv("TMPDIR", root.c_str(), 1);
    std::string const prefix = "grader-sweep";

    Owner const killed = owner(prefix, false);   // left behind
    Owner const alive = owner(prefix, true);     // still grading
    Owner const recent = owner(prefix, false);   // killed a moment ago: maybe a folder being made
    fs::path const users_own = root / (prefix + "-report");  // the same shape of name, not made by the grader
    fs::create_directories(users_own / "images");
    ASSERT_TRUE(fs::is_directory(killed.folder));
    ASSERT_TRUE(fs::is_directory(alive.folder));
    for (fs::path const& folder : {killed.folder, alive.folder, users_own})
        backdate(folder);

    {
        TemporaryFolder const mine(prefix);
        EXPECT_FALSE(fs::exists(killed.folder)) << "what a killed grader left is removed";
        EXPECT_TRUE(fs::is_directory(alive.folder)) << "a folder whose grader lives is kept";
        EXPECT_TRUE(fs::is_directory(recent.folder)) << "a folder changed in the last minute is kept";
        EXPECT_TRUE(fs::is_directory(users_own / "images")) << "a folder the grader did not make is kept";
        EXPECT_TRUE(fs::is_directory(mine.path()));
    }

    close(alive.release);
    waitpid(alive.pid, nullptr, 0);
    if (previous)
        setenv("TMPDIR", kept_tmpdir.c_str(), 1);
    else
        unsetenv("TMPDIR");
    fs::remove_all(root);
}

}  // namespace
}  // namespace grader
