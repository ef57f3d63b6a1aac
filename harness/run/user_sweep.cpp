#include "user_sweep.hpp"

#include "process/process.hpp"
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
#include <sys/ipc.h>
#include <sys/msg.h>
#include <sys/sem.h>
#include <sys/shm.h>
#include <unistd.h>

namespace grader {

bool kill_every_process_of(unsigned user)
{
    // kill(-1) reaches exactly the processes its caller may signal: those of that user; again
    // while some are alive (one forked as the first round went by)
    if (user == 0 || geteuid() != 0)
        return false;
    for (int round = 0; round < 50; ++round) {
        run_as_user(user, [](const void*) { return kill(-1, SIGKILL); }, nullptr);
        if (live_processes_of_users(user, 1).empty())
            return true;
        timespec const pause{0, 1000000};
        nanosleep(&pause, nullptr);
    }
    return false;
}

namespace {

struct Command {
    std::vector<char const*> argv;
    char const* const* environment;
};

}  // namespace

void remove_temporary_files_of(unsigned user)
{
    std::string const owner = std::to_string(user);  // prepared before the child starts
    Command find;
    find.argv = {"/usr/bin/find"};
    for (char const* folder : shared_folders)
        if (access(folder, F_OK) == 0)
            find.argv.push_back(folder);
    for (char const* more : {"-mindepth", "1", "-user", owner.c_str(), "-delete"})
        find.argv.push_back(more);
    find.argv.push_back(nullptr);
    char const* const environment[] = {"PATH=/usr/bin:/bin", "LC_ALL=C", nullptr};
    find.environment = environment;
    run_as_user(
        user,
        [](const void* argument) {
            Command const& command = *static_cast<Command const*>(argument);
            int const null_fd = open("/dev/null", O_RDWR);
            dup2(null_fd, 1);
            dup2(null_fd, 2);
            every_signal_at_its_default();
            execve(command.argv[0], const_cast<char* const*>(command.argv.data()),
                   const_cast<char* const*>(command.environment));
            return -1;
        },
        &find);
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
