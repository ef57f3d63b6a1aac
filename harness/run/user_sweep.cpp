#include "user_sweep.hpp"

#include "run/live_processes.hpp"

#include <cerrno>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <grp.h>
#include <sys/ipc.h>
#include <sys/msg.h>
#include <sys/sem.h>
#include <sys/shm.h>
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
    // kill(-1) reaches exactly the processes its caller may signal: those of that user; again
    // while some are alive (one forked as the first round went by)
    for (int round = 0; round < 50; ++round) {
        as_user(user, [] { kill(-1, SIGKILL); });
        if (live_processes_of_users(user, 1).empty())
            return;
        timespec const pause{0, 1000000};
        nanosleep(&pause, nullptr);
    }
}

void remove_temporary_files_of(unsigned user)
{
    std::string const owner = std::to_string(user);  // before fork: no allocation after it
    std::vector<char const*> argv = {"/usr/bin/find"};
    for (char const* folder : shared_folders)
        if (access(folder, F_OK) == 0)
            argv.push_back(folder);
    for (char const* more : {"-mindepth", "1", "-user", owner.c_str(), "-delete"})
        argv.push_back(more);
    argv.push_back(nullptr);
    char const* const environment[] = {"PATH=/usr/bin:/bin", "LC_ALL=C", nullptr};
    as_user(user, [&] {
        int const null_fd = open("/dev/null", O_RDWR);
        dup2(null_fd, 1);
        dup2(null_fd, 2);
        execve(argv[0], const_cast<char* const*>(argv.data()), const_cast<char* const*>(environment));
    });
}

void remove_ipc_objects_of(unsigned user)
{
    if (geteuid() != 0)
        return;
    // /proc/sysvipc/KIND: a header, then a line per object: key, id, ..., the owner's uid in column
    struct Kind {
        char const* file;
        int uid_column;
        int (*remove)(int);
    };
    static Kind const kinds[] = {
        {"/proc/sysvipc/shm", 7, [](int id) { return shmctl(id, IPC_RMID, nullptr); }},
        {"/proc/sysvipc/msg", 7, [](int id) { return msgctl(id, IPC_RMID, nullptr); }},
        {"/proc/sysvipc/sem", 4, [](int id) { return semctl(id, 0, IPC_RMID); }},
    };
    for (Kind const& kind : kinds) {
        std::ifstream in(kind.file);
        std::string line;
        std::getline(in, line);
        while (std::getline(in, line)) {
            std::istringstream fields(line);
            std::vector<long> values;
            for (long value; fields >> value;)
                values.push_back(value);
            if (int(values.size()) > kind.uid_column && values[std::size_t(kind.uid_column)] == long(user))
                kind.remove(int(values[1]));
        }
    }
}

}  // namespace grader
