#include "user_sweep.hpp"

#include <cerrno>
#include <csignal>
#include <ctime>
#include <string>

#include <fcntl.h>
#include <grp.h>
#include <sys/wait.h>
#include <unistd.h>

namespace grader {

namespace {

// Runs `work` in a child process that has become `user` (real, effective and saved ids), and
// waits for it. The child only makes async-signal-safe calls: the grader has threads.
template <class Work>
void as_user(unsigned user, Work work)
{
    if (user == 0 || geteuid() != 0)
        return;
    pid_t const child = fork();
    if (child == 0) {
        if (setgroups(0, nullptr) != 0 || setresgid(user, user, user) != 0 || setresuid(user, user, user) != 0)
            _exit(1);
        work();
        _exit(0);
    }
    if (child > 0)
        while (waitpid(child, nullptr, 0) < 0 && errno == EINTR) {
        }
}

}  // namespace

void kill_every_process_of(unsigned user)
{
    // kill(-1) reaches exactly the processes its caller may signal: those of that user
    as_user(user, [] {
        for (int round = 0; round < 100 && kill(-1, SIGKILL) == 0; ++round) {
            timespec const pause{0, 1000000};
            nanosleep(&pause, nullptr);
        }
    });
}

void remove_temporary_files_of(unsigned user)
{
    std::string const owner = std::to_string(user);  // before fork: no allocation after it
    char const* const argv[] = {"/usr/bin/find", "/tmp", "/var/tmp", "/dev/shm", "-xdev", "-mindepth", "1",
                                "-user", owner.c_str(), "-delete", nullptr};
    char const* const environment[] = {"PATH=/usr/bin:/bin", "LC_ALL=C", nullptr};
    as_user(user, [&] {
        int const null_fd = open("/dev/null", O_RDWR);
        dup2(null_fd, 1);
        dup2(null_fd, 2);
        execve(argv[0], const_cast<char* const*>(argv), const_cast<char* const*>(environment));
    });
}

}  // namespace grader
