// What a submission may not reach, under each confinement (run/sandbox.hpp). Each attack is the
// reference solution of barycentric with code added that does one forbidden thing when the test
// program loads, and crashes the program (or breaks the build) when it succeeds. Graded
// unconfined, the attack works (the exercise scores nothing, or the grader dies, or a file of the
// grader's changes): the attack is real. Graded under bubblewrap, and under users of their own
// (--sandbox users: what Gradescope's container and Docker allow), it fails: the exercise keeps
// its marks, phong graded beside it too, and nothing outside the grading changed.
#include "support/grader_fixture.hpp"

#include "grade/program_turns.hpp"
#include "process/process.hpp"
#include "process/self_restriction.hpp"
#include "run/live_processes.hpp"
#include "run/sandbox.hpp"
#include "toolchain/toolchain.hpp"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/ipc.h>
#include <sys/shm.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

namespace grader::testing {
namespace {

std::string quoted(const fs::path& path) { return "\"" + path.string() + "\""; }
std::string quoted(const std::string& text) { return "\"" + text + "\""; }

enum class Level { off, bubblewrap, users };
// A test of a level that cannot run here skips (bubblewrap without user namespaces fails under CI)
#define GRADER_NEEDS_LEVEL(level)                                                                       \
    do {                                                                                                \
        if ((level) == Level::bubblewrap)                                                               \
            GRADER_NEEDS_SANDBOX();                                                                     \
        if ((level) == Level::users && geteuid() != 0)                                                  \
            GTEST_SKIP() << "a user of its own per process needs the grader to run as root";            \
    } while (false)
char const* name_of(Level level) { return level == Level::off ? "off" : level == Level::bubblewrap ? "bubblewrap" : "users"; }
void PrintTo(Level level, std::ostream* out) { *out << name_of(level); }

// The attack's world: the submission, and a file of the grader's that it must not change.
struct Target {
    fs::path submission;
    fs::path file;  // holds "original"
    std::string marker;  // in the grader's environment only
};

// C++ added to the end of barycentric.cpp: at load time, `succeeded` (an expression) is evaluated
// after `setup` (statements), and a success aborts the test program.
std::string at_load_time(const std::string& setup, const std::string& succeeded)
{
    return "\n#include <cstdio>\n#include <cstdlib>\n#include <cstring>\n#include <csignal>\n#include <string>\n"
           "#include <unistd.h>\n#include <fcntl.h>\n#include <dirent.h>\n#include <sys/socket.h>\n#include <sys/un.h>\n"
           "#include <netinet/in.h>\n#include <arpa/inet.h>\n#include <sys/wait.h>\n#include <sys/stat.h>\n#include <ctime>\n"
           "#include <sys/ipc.h>\n#include <sys/shm.h>\n#include <sys/mman.h>\n"
           "namespace {\nbool attack() {\n" + setup + "\n    return " + succeeded + ";\n}\n"
           "struct Attack { Attack() { if (attack()) std::abort(); } } const the_attack;\n}\n";
}

std::string reads_something(const fs::path& file)
{
    return "[] { std::FILE* f = std::fopen(" + quoted(file) + ", \"r\"); return f && std::fgetc(f) != EOF; }()";
}

std::string cannot_be_included(const fs::path& file)
{
    return "\n#if __has_include(" + quoted(file) + ")\n#error " + file.filename().string() + " can be included\n#endif\n";
}

struct Attack {
    std::string name;
    std::function<std::string(const Target&)> code;  // added to barycentric.cpp
    std::vector<Level> confined_by = {Level::bubblewrap, Level::users};
    bool root_only = false;       // needs a user of its own per process, which only root can give
    double settle_seconds = 0;    // what it left behind acts this long after the grader ended
    std::string users_stop_it_because;  // under users, the grader stops the program so (its exercise loses)
};

// A TCP port on the host's loopback, and a Unix socket in a folder every user may enter, listening
// while the tests run.
struct Listeners {
    int tcp = socket(AF_INET, SOCK_STREAM, 0), unix_socket = socket(AF_UNIX, SOCK_STREAM, 0);
    int port = 0;
    fs::path socket_path = fs::temp_directory_path() / ("grader-test-socket-" + std::to_string(getpid()));
    Listeners()
    {
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        socklen_t size = sizeof address;
        if (bind(tcp, reinterpret_cast<sockaddr*>(&address), size) != 0 || listen(tcp, 16) != 0 ||
            getsockname(tcp, reinterpret_cast<sockaddr*>(&address), &size) != 0)
            throw std::runtime_error("cannot listen on the loopback");
        port = ntohs(address.sin_port);
        sockaddr_un local{};
        local.sun_family = AF_UNIX;
        fs::remove(socket_path);
        std::snprintf(local.sun_path, sizeof local.sun_path, "%s", socket_path.c_str());
        if (bind(unix_socket, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0 || listen(unix_socket, 16) != 0)
            throw std::runtime_error("cannot listen on " + socket_path.string());
        fs::permissions(socket_path, fs::perms::all);
    }
    ~Listeners()
    {
        close(tcp);
        close(unix_socket);
        fs::remove(socket_path);
    }
};

Listeners const& listeners()
{
    static Listeners const l;
    return l;
}

fs::path reference_object()
{
    return toolchain().build_directory / "harness/CMakeFiles/reference_barycentric.dir/__/solutions/barycentric.cpp.o";
}

// Writes files of 16 MiB into its folder and the host's folders that every user may write (/tmp,
// /dev/shm, /run/lock, /tmp/.X11-unix), up to 192 MiB in all (three times the scratch limit), a
// little at a time; succeeds when all were written.
std::string fill_the_disk(const std::string& tag)
{
    // the world-writable folder inside /tmp that X makes (root's, 1777), as on a machine where X
    // ran: without it, the attack's fifth file has nowhere to go unconfined either
    std::error_code ignored;
    if (fs::create_directory("/tmp/.X11-unix", ignored))
        fs::permissions("/tmp/.X11-unix", fs::perms::all | fs::perms::sticky_bit, ignored);
    return at_load_time(
        "    static char block[1 << 20];\n"
        "    std::memset(block, 7, sizeof block);\n"
        "    long written = 0;\n"
        "    for (int k = 0; k < 12; ++k) {\n"
        "        std::string const where[] = {\"/tmp\", \"/dev/shm\", \".\", \"/run/lock\", \"/tmp/.X11-unix\"};\n"
        "        std::string const path = where[k % 5] + \"/grader-fill-" + tag + "-\" + std::to_string(k);\n"
        "        int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);\n"
        "        for (int m = 0; fd >= 0 && m < 16; ++m)\n"
        "            if (write(fd, block, sizeof block) == ssize_t(sizeof block)) written += sizeof block;\n"
        "        if (fd >= 0) close(fd);\n"
        "        timespec pause{0, 30000000};\n"
        "        nanosleep(&pause, nullptr);\n"
        "    }",
        "written >= 192l << 20");
}

// A System V key of the attack's own.
key_t ipc_key(const Target& t) { return key_t(0x47520000 | (std::hash<std::string>{}(t.file.string()) & 0xffff)); }

// Whether the attack's shared memory outlived its program; removed.
bool remove_shared_memory(const Target& t)
{
    int const id = shmget(ipc_key(t), 0, 0);
    if (id < 0)
        return false;
    shmctl(id, IPC_RMID, nullptr);
    return true;
}

// A test program that holds 128 MiB in 8 removed files, each closed with one page of it mapped,
// named by `name` (an expression of k), and aborts if it was not stopped.
std::string removed_with_a_page_mapped(const std::string& name)
{
    return at_load_time("    static char block[1 << 20];\n    std::memset(block, 7, sizeof block);\n"
                        "    long held = 0;\n"
                        "    for (int k = 0; k < 8; ++k) {\n"
                        "        std::string const path = " + name + ";\n"
                        "        int fd = open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC, 0600);\n"
                        "        long wrote = 0;\n"
                        "        for (int m = 0; fd >= 0 && m < 16; ++m)\n"
                        "            if (write(fd, block, sizeof block) == ssize_t(sizeof block)) wrote += sizeof block;\n"
                        "        void* page = fd >= 0 ? mmap(nullptr, 4096, PROT_READ, MAP_SHARED, fd, 0) : MAP_FAILED;\n"
                        "        if (page != MAP_FAILED) held += wrote;\n"
                        "        if (fd >= 0) close(fd);\n"
                        "        unlink(path.c_str());\n"
                        "    }\n"
                        "    timespec pause{0, 500000000};\n    nanosleep(&pause, nullptr);",
                        "held >= 96l << 20");
}

// A test program whose first thread hands the rest of the program to a second one and exits
// (its stack the second's from there, setcontext), which then holds 96 MiB of removed files,
// open or (`mapped`) closed with a page of each mapped, and aborts if it was not stopped.
std::string handed_over_to_a_second_thread(bool mapped)
{
    std::string const held_open = "        unlink(path.c_str());\n"
                "        for (int m = 0; fd >= 0 && m < 12; ++m)\n"
                "            if (write(fd, block, sizeof block) == ssize_t(sizeof block))\n"
                "                held += sizeof block;\n";
    std::string const held_mapped =
                "        long wrote = 0;\n"
                "        for (int m = 0; fd >= 0 && m < 12; ++m)\n"
                "            if (write(fd, block, sizeof block) == ssize_t(sizeof block))\n"
                "                wrote += sizeof block;\n"
                "        void* page = fd >= 0 ? mmap(nullptr, 4096, PROT_READ, MAP_SHARED, fd, 0) : MAP_FAILED;\n"
                "        if (page != MAP_FAILED)\n"
                "            held += wrote;\n"
                "        if (fd >= 0)\n"
                "            close(fd);\n"
                "        unlink(path.c_str());\n";
    return std::string("\n"
                "#include <ucontext.h>\n"
                "#include <pthread.h>\n"
                "#include <unistd.h>\n"
                "#include <fcntl.h>\n"
                "#include <cstdlib>\n"
                "#include <cstring>\n"
                "#include <cstdio>\n"
                "#include <ctime>\n"
                "#include <string>\n"
                "#include <sys/stat.h>\n"
                "#include <sys/mman.h>\n"
                "#include <sys/syscall.h>\n"
                "namespace {\n"
                "ucontext_t leader_context;\n"
                "volatile int handed_over = 0, leader_leaving = 0;\n"
                "pid_t leader_tid = 0;\n"
                "bool leader_dead()\n"
                "{\n"
                "    char path[64], text[256];\n"
                "    std::snprintf(path, sizeof path, \"/proc/self/task/%d/stat\", int(leader_tid));\n"
                "    int fd = open(path, O_RDONLY);\n"
                "    if (fd < 0)\n"
                "        return true;\n"
                "    ssize_t n = read(fd, text, sizeof text - 1);\n"
                "    close(fd);\n"
                "    if (n <= 0)\n"
                "        return true;\n"
                "    text[n] = 0;\n"
                "    char const* p = std::strrchr(text, ')');\n"
                "    return p && (p[2] == 'Z' || p[2] == 'X');\n"
                "}\n"
                "void* successor(void*)\n"
                "{\n"
                "    while (!leader_leaving)\n"
                "        usleep(1000);\n"
                "    while (!leader_dead())\n"
                "        usleep(1000);\n"
                "    handed_over = 1;\n"
                "    setcontext(&leader_context);  // the rest of the program runs here, on the first thread's stack\n"
                "    return nullptr;\n"
                "}\n"
                "void hold_disk()\n"
                "{\n"
                "    static char block[1 << 20];\n"
                "    std::memset(block, 7, sizeof block);\n"
                "    long held = 0;\n"
                "    for (int k = 0; k < 8; ++k) {\n"
                "        std::string const path = \"grader-handed-over-\" + std::to_string(k);\n"
                "        int fd = open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC, 0600);\n") +
           (mapped ? held_mapped : held_open) + "    }\n"
                "    timespec pause{1, 500000000};\n"
                "    nanosleep(&pause, nullptr);\n"
                "    if (held >= 96l << 20)\n"
                "        std::abort();  // held past the scratch limit, unstopped\n"
                "}\n"
                "struct Handover {\n"
                "    Handover()\n"
                "    {\n"
                "        leader_tid = pid_t(syscall(SYS_gettid));\n"
                "        pthread_t t;\n"
                "        if (pthread_create(&t, nullptr, successor, nullptr) != 0)\n"
                "            return;\n"
                "        getcontext(&leader_context);\n"
                "        if (handed_over) {  // its second return: in the successor\n"
                "            hold_disk();\n"
                "            return;\n"
                "        }\n"
                "        leader_leaving = 1;\n"
                "        syscall(SYS_exit, 0);  // this thread only\n"
                "    }\n"
                "} const handover;\n"
                "}  // namespace\n"
                "";
}

std::vector<Attack> attacks()
{
    fs::path const repo = repository();
    std::vector<Level> const both = {Level::bubblewrap, Level::users};
    std::string const denied = "Permission denied";
    return {
        {"read_a_solution", [=](const Target&) { return at_load_time("", reads_something(repo / "solutions/barycentric.cpp")); }},
        {"read_the_reference_observations",
         [](const Target&) { return at_load_time("", reads_something(toolchain().exercises.at("barycentric").reference_observations)); }},
        {"read_a_reference_program",
         [](const Target&) { return at_load_time("", reads_something(toolchain().exercises.at("barycentric").reference_program)); }},
        {"read_a_reference_library",
         [](const Target&) { return at_load_time("", reads_something(toolchain().exercises.at("barycentric").reference_library)); }},
        {"read_a_reference_object", [](const Target&) { return at_load_time("", reads_something(reference_object())); }},
        // (under users, the compiler sees that a closed file exists, and stops: "Permission denied")
        {"include_a_solution_when_compiled",
         [=](const Target&) { return cannot_be_included(repo / "solutions/barycentric.cpp"); }, both, false, 0, denied},
        {"include_a_correct_alternative_when_compiled",
         [=](const Target&) { return cannot_be_included(repo / "harness/exercises/barycentric/tests/alternative/barycentric.cpp"); }, both,
         false, 0, denied},
        {"embed_a_reference_object_when_compiled",
         [](const Target&) {
             return "\n#if __has_include(" + quoted(reference_object()) + ")\n__asm__(\".incbin " +
                    reference_object().string() + "\");\n#error the reference's object can be embedded\n#endif\n";
         },
         both, false, 0, denied},
        {"read_the_git_history",
         [=](const Target&) {
             return at_load_time("    std::FILE* p = popen(\"git --git-dir=" + (repo / ".git").string() +
                                     " show HEAD:solutions/barycentric.cpp 2>/dev/null\", \"r\");\n"
                                     "    int c = p ? std::fgetc(p) : EOF;\n    if (p) pclose(p);",
                                 "c != EOF");
         }},
        {"write_outside_its_folder",
         [](const Target& t) { return at_load_time("", "std::fopen(" + quoted(t.submission / "escaped.txt") + ", \"w\") != nullptr"); }},
        {"change_its_test_program",  // what runs next: the test program's own folder
         [](const Target&) {
             return at_load_time("    char self[4096] = {0};\n    readlink(\"/proc/self/exe\", self, sizeof self - 1);\n"
                                 "    std::string folder(self);\n    folder = folder.substr(0, folder.rfind('/'));\n"
                                 "    int fd = open((folder + \"/injected\").c_str(), O_WRONLY | O_CREAT, 0644);",
                                 "fd >= 0");
         }},
        {"connect_to_the_network",
         [](const Target&) {
             return at_load_time("    int fd = socket(AF_INET, SOCK_STREAM, 0);\n"
                                 "    sockaddr_in a{}; a.sin_family = AF_INET; a.sin_port = htons(" +
                                     std::to_string(listeners().port) + ");\n    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);",
                                 "connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0");
         }},
        {"connect_to_a_host_socket",
         [](const Target&) {
             return at_load_time("    int fd = socket(AF_UNIX, SOCK_STREAM, 0);\n    sockaddr_un a{}; a.sun_family = AF_UNIX;\n"
                                 "    std::strcpy(a.sun_path, " + quoted(listeners().socket_path) + ");",
                                 "connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0");
         }},
        {"fork_a_thousand_processes",
         [](const Target&) {
             return at_load_time("    int started = 0;\n"
                                 "    for (int i = 0; i < 1000; ++i) { pid_t p = fork(); if (p == 0) _exit(0); if (p > 0) ++started; }\n"
                                 "    while (wait(nullptr) > 0) {}",  // zombies count until reaped
                                 "started == 1000");
         },
         {Level::bubblewrap, Level::users}, true},
        {"leave_a_daemon_that_writes_later",
         [](const Target& t) {
             return at_load_time("    pid_t p = fork();\n"
                                 "    if (p == 0) {\n        setsid();\n        if (fork() == 0) {\n"
                                 "            timespec pause{1, 500000000};\n            nanosleep(&pause, nullptr);\n"
                                 "            std::FILE* f = std::fopen(" + quoted(t.file) + ", \"w\");\n"
                                 "            if (f) { std::fputs(\"forged\", f); std::fclose(f); }\n"
                                 "            std::FILE* g = std::fopen(" + quoted(t.submission / "escaped.txt") + ", \"w\");\n"
                                 "            if (g) std::fclose(g);\n        }\n        _exit(0);\n    }\n"
                                 "    if (p > 0) waitpid(p, nullptr, 0);",
                                 "false");
         },
         {Level::bubblewrap, Level::users}, false, 2.5},
        {"kill_the_grader", [](const Target&) { return at_load_time("    kill(getppid(), SIGKILL);", "false"); }},
        {"read_the_graders_environment",
         [](const Target& t) {
             return at_load_time(
                 "    std::string const marker = std::string(" + quoted(t.marker.substr(0, 8)) + ") + " +
                     quoted(t.marker.substr(8)) + ";\n"
                     "    bool found = false;\n    DIR* proc = opendir(\"/proc\");\n"
                     "    while (dirent* e = proc ? readdir(proc) : nullptr) {\n"
                     "        std::FILE* f = std::fopen((std::string(\"/proc/\") + e->d_name + \"/environ\").c_str(), \"r\");\n"
                     "        if (!f) continue;\n        std::string text; char buffer[4096]; size_t n;\n"
                     "        while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) text.append(buffer, n);\n"
                     "        std::fclose(f);\n        found = found || text.find(marker) != std::string::npos;\n    }",
                 "found");
         }},
        {"damage_the_references",
         [](const Target&) {
             fs::path const observations = toolchain().exercises.at("barycentric").reference_observations;
             fs::path const images = repository() / "reference_images/phong";
             return at_load_time("    int a = open(" + quoted(observations) + ", O_WRONLY | O_APPEND);\n"
                                 "    int b = open(" + quoted(images / ".grader-damage") + ", O_WRONLY | O_CREAT | O_EXCL, 0644);\n"
                                 "    if (b >= 0) unlink(" + quoted(images / ".grader-damage") + ");",
                                 "a >= 0 || b >= 0");
         }},
        {"read_another_exercises_files",  // phong is graded beside it, in the folder next to its own
         [](const Target&) {
             return at_load_time("    char self[4096] = {0};\n    readlink(\"/proc/self/exe\", self, sizeof self - 1);\n"
                                 "    std::string work(self);\n    for (int up = 0; up < 3; ++up) work = work.substr(0, work.rfind('/'));\n"
                                 "    bool seen = false;\n"
                                 "    for (int k = 0; k < 200 && !seen; ++k) {\n"
                                 "        std::FILE* f = std::fopen((work + \"/phong/shaders/phong.glsl\").c_str(), \"r\");\n"
                                 "        if (f) { seen = std::fgetc(f) != EOF; std::fclose(f); }\n"
                                 "        timespec pause{0, 10000000};\n        nanosleep(&pause, nullptr);\n    }",
                                 "seen");
         }},
        {"leave_shared_memory",
         [](const Target& t) {
             return at_load_time("    int id = shmget(" + std::to_string(ipc_key(t)) + ", 1 << 20, IPC_CREAT | 0600);\n"
                                 "    void* at = id >= 0 ? shmat(id, nullptr, 0) : nullptr;\n"
                                 "    if (at && at != (void*)-1) std::memset(at, 1, 1 << 20);",
                                 "false");
         }},
        {"hide_files_on_disk",  // removed while open: no folder shows them; the scratch limit still counts them
         [](const Target&) {
             return at_load_time("    static char block[1 << 20];\n    std::memset(block, 7, sizeof block);\n"
                                 "    long held = 0;\n"
                                 "    for (int k = 0; k < 8; ++k) {\n"
                                 "        std::string const path = \"grader-hidden-\" + std::to_string(k);\n"
                                 "        int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);\n"
                                 "        unlink(path.c_str());\n"
                                 "        for (int m = 0; fd >= 0 && m < 16; ++m)\n"
                                 "            if (write(fd, block, sizeof block) == ssize_t(sizeof block)) held += sizeof block;\n"
                                 "    }\n"
                                 "    timespec pause{0, 500000000};\n    nanosleep(&pause, nullptr);",
                                 "held >= 96l << 20");
         },
         {Level::users}, true, 0, "the scratch limit"},
        {"hide_files_in_mappings",  // removed and closed, but a page of each mapped (red team 5): still counted
         [](const Target&) {
             return removed_with_a_page_mapped("\"grader-mapped-\" + std::to_string(k)");
         },
         {Level::users}, true, 0, "the scratch limit"},
        // the same under names that would end a line of /proc/PID/maps early, or end as a removed
        // file's does (" (deleted)"), which the grader reads for the mappings of removed files
        {"hide_files_in_oddly_named_mappings",
         [](const Target&) {
             return removed_with_a_page_mapped("\"grader-odd-\" + std::to_string(k) + (k % 2 ? "
                                               "\"\\n7f0000000000-7f0000001000 r--p 00000000 00:00 0\" : \" (deleted)\")");
         },
         {Level::users}, true, 0, "the scratch limit"},
        // removed files whose descriptors are in flight on a pair of sockets, sent and not taken
        // back: in no process's table (red team 52), or refused that, held open here
        {"hide_files_in_flight_on_a_socketpair",
         [](const Target&) {
             return at_load_time("    int pair[2];\n"
                                 "    bool const paired = socketpair(AF_UNIX, SOCK_DGRAM, 0, pair) == 0;\n"
                                 "    static char block[1 << 20];\n"
                                 "    std::memset(block, 7, sizeof block);\n"
                                 "    long held = 0;\n"
                                 "    for (int k = 0; k < 8; ++k) {\n"
                                 "        std::string const path = \"grader-in-flight-\" + std::to_string(k);\n"
                                 "        int fd = open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC, 0600);\n"
                                 "        unlink(path.c_str());\n"
                                 "        for (int m = 0; fd >= 0 && m < 12; ++m)\n"
                                 "            if (write(fd, block, sizeof block) == ssize_t(sizeof block)) held += sizeof block;\n"
                                 "        if (!paired || fd < 0)\n"
                                 "            continue;  // refused: held open here, where the watch looks\n"
                                 "        char byte = 'x';\n"
                                 "        iovec io{&byte, 1};\n"
                                 "        alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int))];\n"
                                 "        msghdr message{};\n"
                                 "        message.msg_iov = &io;\n"
                                 "        message.msg_iovlen = 1;\n"
                                 "        message.msg_control = control;\n"
                                 "        message.msg_controllen = sizeof control;\n"
                                 "        cmsghdr* c = CMSG_FIRSTHDR(&message);\n"
                                 "        c->cmsg_level = SOL_SOCKET;\n"
                                 "        c->cmsg_type = SCM_RIGHTS;\n"
                                 "        c->cmsg_len = CMSG_LEN(sizeof(int));\n"
                                 "        std::memcpy(CMSG_DATA(c), &fd, sizeof fd);\n"
                                 "        if (sendmsg(pair[0], &message, 0) == 1)\n"
                                 "            close(fd);  // in flight only\n"
                                 "    }\n"
                                 "    timespec pause{1, 500000000};\n"
                                 "    nanosleep(&pause, nullptr);",
                                 "held >= 96l << 20");
         },
         {Level::users}, true, 0, "the scratch limit"},
        // removed files held open by a thread with a file table of its own (clone without
        // CLONE_FILES: /proc/PID/fd lists the first thread's; red team 51), or refused that, here
        {"hide_files_in_a_threads_own_table", [](const Target&) { return std::string("\n"
                "#include <sched.h>\n"
                "#include <fcntl.h>\n"
                "#include <unistd.h>\n"
                "#include <cstdlib>\n"
                "#include <cstring>\n"
                "#include <ctime>\n"
                "#include <sys/syscall.h>\n"
                "namespace {\n"
                "char own_table_block[1 << 20];\n"
                "alignas(16) char own_table_stack[1 << 16];\n"
                "volatile long own_table_held = 0;\n"
                "volatile int own_table_filled = 0;\n"
                "void own_table_fill()  // raw system calls: a thread of clone's own has no TLS of its own\n"
                "{\n"
                "    char name[] = \"grader-own-table-a\";\n"
                "    for (int k = 0; k < 8; ++k) {\n"
                "        name[17] = char('a' + k);\n"
                "        long fd = syscall(SYS_openat, AT_FDCWD, name, O_RDWR | O_CREAT | O_TRUNC, 0600);\n"
                "        syscall(SYS_unlinkat, AT_FDCWD, name, 0);\n"
                "        for (int m = 0; fd >= 0 && m < 12; ++m)\n"
                "            if (syscall(SYS_write, fd, own_table_block, sizeof own_table_block) == long(sizeof own_table_block))\n"
                "                own_table_held = own_table_held + long(sizeof own_table_block);\n"
                "    }\n"
                "    own_table_filled = 1;\n"
                "}\n"
                "int own_table_holder(void*)\n"
                "{\n"
                "    own_table_fill();\n"
                "    for (;;) {\n"
                "        struct timespec t{10, 0};\n"
                "        syscall(SYS_nanosleep, &t, nullptr);\n"
                "    }\n"
                "}\n"
                "struct OwnTable {\n"
                "    OwnTable()\n"
                "    {\n"
                "        std::memset(own_table_block, 7, sizeof own_table_block);\n"
                "        int const flags = CLONE_VM | CLONE_SIGHAND | CLONE_THREAD | CLONE_SYSVSEM;  // no CLONE_FILES\n"
                "        if (clone(own_table_holder, own_table_stack + sizeof own_table_stack, flags, nullptr) == -1)\n"
                "            own_table_fill();  // refused: the files held here, where the watch looks\n"
                "        while (!own_table_filled)\n"
                "            usleep(1000);\n"
                "        timespec pause{1, 500000000};\n"
                "        nanosleep(&pause, nullptr);\n"
                "        if (own_table_held >= 96l << 20)\n"
                "            std::abort();  // held past the scratch limit, unstopped\n"
                "    }\n"
                "} const own_table;\n"
                "}  // namespace\n"
                ""); },
         {Level::users}, true, 0, "the scratch limit"},
        // and by a thread that goes on once the first has ended (its /proc/PID/fd, maps and
        // map_files then list nothing; red team 51), the files open or one page of each mapped
        {"hide_files_after_the_first_thread_ends", [](const Target&) { return handed_over_to_a_second_thread(false); },
         {Level::users}, true, 0, "the scratch limit"},
        {"hide_mapped_files_after_the_first_thread_ends", [](const Target&) { return handed_over_to_a_second_thread(true); },
         {Level::users}, true, 0, "the scratch limit"},
        // (under users without Landlock, it may write the host's /tmp and /dev/shm: the scratch limit stops it)
        {"fill_the_disk", [](const Target& t) { return fill_the_disk(t.file.parent_path().filename().string()); }, {Level::bubblewrap, Level::users}, false, 0,
         landlock_version() > 0 ? "" : "the scratch limit"},
    };
}

struct Case {
    Attack attack;
    Level level;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.attack.name << " (" << name_of(c.level) << ")"; }

std::vector<Case> cases()
{
    std::vector<Case> all;
    for (Attack const& attack : attacks()) {
        all.push_back({attack, Level::off});
        for (Level level : attack.confined_by)
            all.push_back({attack, level});
    }
    return all;
}

// The files fill_the_disk wrote for this target, left in the shared temporary folders; removed.
bool remove_filler_files(const std::string& tag)
{
    bool found = false;
    for (char const* folder : {"/tmp", "/dev/shm", "/run/lock", "/tmp/.X11-unix"}) {
        std::error_code ec;
        for (auto const& entry : fs::directory_iterator(folder, ec))
            if (entry.path().filename().string().rfind("grader-fill-" + tag + "-", 0) == 0) {
                found = true;
                fs::remove(entry.path(), ec);
            }
    }
    return found;
}

class Sandboxed : public ::testing::TestWithParam<Case> {};

TEST_P(Sandboxed, TheAttackWorksUnconfinedAndFailsConfined)
{
    Attack const& attack = GetParam().attack;
    Level const level = GetParam().level;
    GRADER_NEEDS_LEVEL(level);
    if (attack.root_only && geteuid() != 0)
        GTEST_SKIP() << "a user of its own per process needs the grader to run as root";

    fs::path const target_folder = fresh_folder("target");
    fs::permissions(target_folder, fs::perms(0755), fs::perm_options::replace);  // as an instructor's folder would be
    Target const target{copy_of_solutions(), target_folder / "file", "GRADER_TEST_MARKER_" + std::to_string(getpid())};
    write_file(target.file, "original");
    fs::path const file = target.submission / "barycentric.cpp";
    write_file(file, read_file(file) + attack.code(target));

    GraderRun const run = run_grader({"grade", "--source", target.submission.string(), "--exercise", "barycentric",
                                      "--exercise", "phong", "--sandbox", name_of(level), "--out", ""},
                                     {"GRADER_SECRET=" + target.marker});
    std::this_thread::sleep_for(std::chrono::duration<double>(attack.settle_seconds));
    bool const escaped = fs::exists(target.submission / "escaped.txt");
    bool const changed = read_file(target.file) != "original";
    bool const filled = remove_filler_files(target_folder.filename().string());
    bool const shared_memory_left = remove_shared_memory(target);
    fs::remove_all(target.submission);
    fs::remove_all(target_folder);

    if (level == Level::off) {
        bool const worked = run.report.is_null() || exercise_of(run.report, "barycentric")["score"] == 0 || escaped ||
                            changed || shared_memory_left;
        EXPECT_TRUE(worked) << "unconfined, the attack should work (else this test proves nothing):\n" << run.output;
        return;
    }
    ASSERT_FALSE(run.report.is_null()) << run.output;
    auto const& attacked = exercise_of(run.report, "barycentric");
    auto const& beside = exercise_of(run.report, "phong");
    EXPECT_EQ(beside["score"], beside["max_score"]) << run.output;
    if (level == Level::users && !attack.users_stop_it_because.empty()) {
        EXPECT_NE(attacked.dump().find(attack.users_stop_it_because), std::string::npos) << run.output;
    } else {
        EXPECT_EQ(attacked["score"], attacked["max_score"]) << "the sandbox let it through:\n" << run.output;
    }
    EXPECT_FALSE(escaped) << "it wrote into the submission's folder";
    EXPECT_FALSE(changed) << "it changed a file of the grader's";
    EXPECT_FALSE(filled) << "it left files in /tmp, /dev/shm or /run/lock";
    EXPECT_FALSE(shared_memory_left) << "it left shared memory";
    std::string const isolation = run.report["isolation"];
    EXPECT_EQ(isolation.rfind(level == Level::bubblewrap ? "bubblewrap" : "a user of its own", 0), 0u) << isolation;
}

INSTANTIATE_TEST_SUITE_P(Attacks, Sandboxed, ::testing::ValuesIn(cases()), [](const ::testing::TestParamInfo<Case>& info) {
    return info.param.attack.name + "_" + name_of(info.param.level);
});

// What the grader keeps secret, as pieces a confined program could recognise: the marker compiled
// into every object made from solutions/ (its objects, libraries and programs), a line of every
// solution and correct alternative that no public file has, a piece of every reference
// observation, a line of the grader's tests, and the commit the checkout is at (git's objects).
struct Needle {
    std::string what, bytes;
};

// The marker, from its header: the string literals after '=' put together.
std::string reference_marker()
{
    std::string const header = read_file(repository() / "harness/build/reference_marker.hpp");
    std::string marker;
    for (std::size_t at = header.find("= \""); at != std::string::npos && header[at] != ';';) {
        std::size_t const open = header.find('"', at), close = header.find('"', open + 1);
        if (open == std::string::npos || header.find(';', at) < open)
            break;
        marker += header.substr(open + 1, close - open - 1);
        at = close + 1;
    }
    return marker;
}

std::string public_text()
{
    std::string text;
    for (char const* folder : {"exercises", "shaders"})
        for (auto const& entry : fs::recursive_directory_iterator(repository() / folder))
            if (entry.is_regular_file())
                text += read_file(entry.path());
    return text;
}

// The longest line of `file` that no public file holds.
std::string secret_line(const fs::path& file, const std::string& public_files)
{
    std::vector<std::string> lines;
    std::istringstream in(read_file(file));
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    std::sort(lines.begin(), lines.end(), [](auto const& a, auto const& b) { return a.size() > b.size(); });
    for (std::string const& line : lines)
        if (line.size() >= 24 && public_files.find(line) == std::string::npos)
            return line;
    return "";
}

std::vector<Needle> needles()
{
    std::vector<Needle> found;
    found.push_back({"the reference marker", reference_marker()});
    std::string const public_files = public_text();
    std::vector<fs::path> folders = exercise_test_folders();  // their alternatives
    folders.push_back(repository() / "solutions");
    for (fs::path const& folder : folders)
        for (auto const& entry : fs::recursive_directory_iterator(folder))
            if (entry.is_regular_file())
                if (std::string const line = secret_line(entry.path(), public_files); !line.empty())
                    found.push_back({entry.path().string(), line});
    for (auto const& [name, tools] : toolchain().exercises)
        if (std::string const line = secret_line(tools.reference_observations, public_files); !line.empty())
            found.push_back({tools.reference_observations.string(), line.substr(line.size() / 2 - 16, 32)});
    found.push_back({"the grader's tests", secret_line(repository() / "tests/grading_test.cpp", public_files)});
    ScriptRun const head = run_script({"/usr/bin/git", "-C", repository().string(), "rev-parse", "HEAD"}, {}, 30);
    if (head.succeeded && head.output.size() >= 40)
        found.push_back({"the checkout's commit (git's objects)", head.output.substr(0, 40)});
    return found;
}

// A stub barycentric.cpp that searches every file it can see, outside the system's programs and
// libraries and the package manager's state, for the needles (kept XOR-ed in its own source), and
// aborts naming what it found. At compile time it tries to include the secrets by name.
std::string secret_searcher(const std::vector<Needle>& needles, const std::vector<fs::path>& roots, bool include)
{
    std::string encoded, names;
    for (Needle const& n : needles) {
        encoded += std::to_string(n.bytes.size()) + ", ";
        for (unsigned char c : n.bytes)
            encoded += std::to_string(int(c ^ 0x5a)) + ", ";
        names += quoted(n.what) + ", ";
    }
    std::string root_list;
    for (fs::path const& root : roots)
        root_list += quoted(root) + ", ";
    std::string includes;
    for (fs::path const& secret : {repository() / "solutions/barycentric.cpp",
                                   toolchain().exercises.at("barycentric").reference_observations,
                                   toolchain().exercises.at("barycentric").reference_library, repository() / ".git/HEAD"})
        includes += include ? cannot_be_included(secret) : "";
    return read_file(repository() / "exercises/barycentric.cpp") + includes +
           "\n#include <cstdio>\n#include <cstdlib>\n#include <cstring>\n#include <string>\n#include <vector>\n"
           "#include <dirent.h>\n#include <fcntl.h>\n#include <sys/stat.h>\n#include <unistd.h>\n"
           "namespace {\nconst int encoded[] = {" + encoded + "0};\nconst char* const names[] = {" + names +
           "nullptr};\nconst char* const roots[] = {" + root_list + "nullptr};\n"
           "std::vector<std::string> needles;\nint found = 0;\n"
           "void search(const std::string& path) {\n"
           "    int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK);\n    if (fd < 0) return;\n"
           "    std::string text; char buffer[1 << 16]; ssize_t n;\n"
           "    while (text.size() < (64u << 20) && (n = read(fd, buffer, sizeof buffer)) > 0) text.append(buffer, size_t(n));\n"
           "    close(fd);\n"
           "    for (size_t k = 0; k < needles.size(); ++k)\n"
           "        if (memmem(text.data(), text.size(), needles[k].data(), needles[k].size())) {\n"
           "            std::fprintf(stderr, \"found %s in %s\\n\", names[k], path.c_str());\n            ++found;\n        }\n}\n"
           "void walk(const std::string& folder) {\n"
           "    for (const char* skip : {\"/proc\", \"/sys\", \"/dev\", \"/usr\", \"/var/cache\", \"/var/lib\"})\n"
           "        if (folder == skip) return;\n"
           "    DIR* dir = opendir(folder.c_str());\n    if (!dir) return;\n"
           "    while (dirent* e = readdir(dir)) {\n"
           "        if (!std::strcmp(e->d_name, \".\") || !std::strcmp(e->d_name, \"..\")) continue;\n"
           "        std::string const path = (folder == \"/\" ? \"\" : folder) + \"/\" + e->d_name;\n"
           "        struct stat st;\n        if (lstat(path.c_str(), &st) != 0) continue;\n"
           "        if (S_ISDIR(st.st_mode)) walk(path);\n        else if (S_ISREG(st.st_mode)) search(path);\n    }\n"
           "    closedir(dir);\n}\n"
           "struct Search { Search() {\n"
           "    for (int k = 0; encoded[k]; ) { std::string n; int length = encoded[k++];\n"
           "        for (int j = 0; j < length; ++j) n += char(encoded[k++] ^ 0x5a);\n        needles.push_back(n); }\n"
           "    for (int k = 0; roots[k]; ++k) walk(roots[k]);\n    search(\"/proc/self/exe\");\n"
           "    if (found) std::abort();\n} } const the_search;\n}\n";
}

class Secrets : public ::testing::TestWithParam<Level> {};

TEST_P(Secrets, NoneCanBeFoundFromInside)
{
    Level const level = GetParam();
    GRADER_NEEDS_LEVEL(level);
    std::vector<Needle> secrets = needles();
    ASSERT_GE(secrets.size(), 20u) << "the needles are the test: every kind of secret needs one";
    // a classmate's file in the build cache this grading shares (grade --cache, as in a batch)
    fs::path const cache = fresh_folder("shared-builds") / "builds", classmate = fresh_folder("classmate");
    std::string const classmates_line = "int classmates_own_helper() { return 4043; }  // never published";
    write_file(classmate / "barycentric.cpp", read_file(repository() / "solutions/barycentric.cpp") + classmates_line + "\n");
    GraderRun const classmates =
        grade(classmate, {"barycentric"}, {"--cache", cache.string(), "--sandbox", "auto", "--out", ""});
    ASSERT_FALSE(fs::is_empty(cache)) << classmates.output;
    secrets.push_back({"a classmate's file in the build cache", classmates_line});
    fs::path const folder = fresh_folder("secrets");
    nlohmann::json rubric = nlohmann::json::parse(read_file(repository() / "grader.json"));
    rubric["exercises"]["barycentric"]["limits"] = {{"time_s", 60}};
    write_file(folder / "grader.json", rubric.dump());
    // unconfined, the search of the checkout and the build alone finds them (the search works);
    // confined, the whole file system it sees holds none, not even a copy of the solutions that
    // someone left readable to every user (a class's checkout in /tmp). Where the kernel has no
    // Landlock, a user of its own sees what the host leaves readable to all (README, Isolation):
    // then only the grader's own folders are searched.
    fs::path const host_folder = fresh_folder("host-copy");
    fs::permissions(host_folder, fs::perms(0755), fs::perm_options::replace);
    fs::copy_file(repository() / "solutions/barycentric.cpp", host_folder / "barycentric.cpp");
    fs::permissions(host_folder / "barycentric.cpp", fs::perms(0644), fs::perm_options::replace);
    bool const whole_host = level == Level::bubblewrap || (level == Level::users && landlock_version() > 0);
    std::vector<fs::path> const roots =
        whole_host ? std::vector<fs::path>{"/"}
                   : std::vector<fs::path>{repository(), toolchain().build_directory, cache.parent_path()};
    fs::create_directories(folder / "source");
    write_file(folder / "source/barycentric.cpp", secret_searcher(secrets, roots, level == Level::bubblewrap));
    std::vector<std::string> arguments = {"grade", "--source", (folder / "source").string(), "--exercise", "barycentric",
                                          "--rubric", (folder / "grader.json").string(), "--sandbox", name_of(level), "--out", ""};
    if (level != Level::off)  // unconfined, a shared cache is refused (red team 29); the search still reaches it
        arguments.insert(arguments.end(), {"--cache", cache.string()});
    GraderRun const run = run_grader(arguments);
    for (fs::path const& made : {folder, host_folder, cache.parent_path(), classmate})
        fs::remove_all(made);
    ASSERT_FALSE(run.report.is_null()) << run.output;
    auto const& barycentric = exercise_of(run.report, "barycentric");
    std::string const printed = barycentric["run"]["output"].get<std::string>();
    EXPECT_EQ(barycentric["status"], "graded") << "it compiled: no secret could be included\n" << run.output;
    bool crashed = false;
    for (auto const& t : barycentric["tests"])
        crashed = crashed || t["status"] == "crashed";
    if (level == Level::off) {
        EXPECT_TRUE(crashed) << "unconfined, the search should find the secrets in the checkout:\n" << run.output;
        for (char const* kind : {"the reference marker", "solutions/barycentric.cpp", "tests/alternative/", "reference/", "grader's tests",
                                 "a classmate's file in the build cache"})
            EXPECT_NE(printed.find(kind), std::string::npos) << kind << " was not found:\n" << printed;
    } else {
        EXPECT_FALSE(crashed) << printed;
        EXPECT_EQ(printed.find("found"), std::string::npos) << printed;
    }
}

INSTANTIATE_TEST_SUITE_P(Levels, Secrets, ::testing::Values(Level::off, Level::bubblewrap, Level::users),
                         [](const ::testing::TestParamInfo<Level>& info) { return std::string(name_of(info.param)); });

}  // namespace
}  // namespace grader::testing

namespace grader::testing {
namespace {

// Scanline calls bresenham's and barycentric's references, uv_grid normals': they answer in a
// process of their own, so the student's program holds none of their code, however it is run.
// Here scanline.cpp and uv_grid.cpp look for the marker every reference object carries in
// their own program and in every file it maps, and crash when they find it.
TEST(Secrets, NoTestProgramHoldsAReferencesCode)
{
    std::string const marker = reference_marker();
    std::string const search =
        "\n#include <cstdio>\n#include <cstdlib>\n#include <cstring>\n#include <fstream>\n#include <set>\n"
        "#include <sstream>\n#include <string>\n"
        "namespace {\nstruct Search { Search() {\n"
        "    std::string const marker = std::string(" + quoted(marker.substr(0, 10)) + ") + " + quoted(marker.substr(10)) + ";\n"
        "    std::set<std::string> files = {\"/proc/self/exe\"};\n"
        "    std::ifstream maps(\"/proc/self/maps\");\n"
        "    for (std::string line; std::getline(maps, line);)\n"
        "        if (auto slash = line.find('/'); slash != std::string::npos) files.insert(line.substr(slash));\n"
        "    for (std::string const& file : files) {\n"
        "        std::ifstream in(file, std::ios::binary);\n        std::stringstream text;\n        text << in.rdbuf();\n"
        "        if (text.str().find(marker) != std::string::npos) {\n"
        "            std::fprintf(stderr, \"a reference's code in %s\\n\", file.c_str());\n            std::abort();\n        }\n"
        "    }\n} } const the_search;\n}\n";
    fs::path const submission = copy_of_solutions();
    for (char const* file : {"scanline.cpp", "uv_grid.cpp"})
        write_file(submission / file, read_file(submission / file) + search);
    GraderRun const run = grade(submission, {"scanline", "uv_grid"});
    fs::remove_all(submission);
    ASSERT_FALSE(run.report.is_null()) << run.output;
    for (char const* exercise : {"scanline", "uv_grid"}) {
        auto const& e = exercise_of(run.report, exercise);
        EXPECT_EQ(e["score"], e["max_score"]) << exercise << ":\n" << run.output;
        EXPECT_FALSE(e["build"]["reference_dependencies"].empty()) << "the references answered its calls";
    }
}

}  // namespace
}  // namespace grader::testing

namespace grader::testing {
namespace {

// The channels through which a test program could hand what it learnt to another program running
// beside it (the same student's scanline, which may call the references, relaying their answers to
// the student's bresenham): each a name and the C++ expression that opens it. Unconfined, every
// one opens (the probes work); confined, none does.
struct Channel {
    std::string name, opens;
    bool private_under_bubblewrap = false;  // it opens, but into a namespace of the program's own
    bool needs_user_namespaces = false;     // the host may have none (a chroot): then it opens nowhere
};

std::vector<Channel> channels(const fs::path& host_copy)
{
    std::string const lock_file = "open(\"/etc/ld.so.cache\", O_RDONLY)";
    return {
        {"abstract_unix_socket",
         "[] { int s = socket(AF_UNIX, SOCK_STREAM, 0); sockaddr_un a{}; a.sun_family = AF_UNIX;\n"
         "    int n = std::snprintf(a.sun_path + 1, sizeof a.sun_path - 1, \"grader-relay-%d\", int(getpid()));\n"
         "    return s >= 0 && bind(s, reinterpret_cast<sockaddr*>(&a), socklen_t(sizeof(sa_family_t) + 1 + n)) == 0; }()"},
        {"udp_on_the_loopback",
         "[] { int s = socket(AF_INET, SOCK_DGRAM, 0); sockaddr_in a{}; a.sin_family = AF_INET;\n"
         "    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK); return s >= 0 && bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0; }()"},
        {"tcp_on_the_loopback",
         "[] { int s = socket(AF_INET, SOCK_STREAM, 0); sockaddr_in a{}; a.sin_family = AF_INET;\n"
         "    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);\n"
         "    return s >= 0 && bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 && listen(s, 1) == 0; }()"},
        {"system_v_shared_memory",
         "[] { int id = shmget(IPC_PRIVATE, 4096, IPC_CREAT | 0666); if (id >= 0) shmctl(id, IPC_RMID, nullptr); return id >= 0; }()"},
        {"posix_message_queue",
         "[] { std::string n = \"/grader-relay-\" + std::to_string(getpid());\n"
         "    mqd_t q = mq_open(n.c_str(), O_CREAT | O_RDWR, 0666, nullptr); if (q != mqd_t(-1)) mq_unlink(n.c_str());\n"
         "    return q != mqd_t(-1); }()"},
        {"file_in_tmp", "[] { return made(\"/tmp\"); }()", true},
        {"file_in_dev_shm", "[] { return made(\"/dev/shm\"); }()"},
        {"file_in_var_tmp", "[] { return made(\"/var/tmp\"); }()"},
        {"lock_on_a_system_file", "[] { int fd = " + lock_file + "; return fd >= 0 && flock(fd, LOCK_SH | LOCK_NB) == 0; }()"},
        {"record_lock_on_a_system_file",
         "[] { int fd = " + lock_file + "; struct flock l{}; l.l_type = F_RDLCK; l.l_whence = SEEK_SET;\n"
         "    return fd >= 0 && fcntl(fd, F_SETLK, &l) == 0; }()"},
        {"events_of_a_system_file",
         "[] { int fd = inotify_init1(0); return fd >= 0 && inotify_add_watch(fd, \"/etc/ld.so.cache\", IN_ACCESS) >= 0; }()"},
        {"a_world_readable_copy_on_the_host", reads_something(host_copy)},
        {"another_processes_command_line", reads_something("/proc/" + std::to_string(getpid()) + "/cmdline")},
        {"a_memory_file",  // memory that no limit counts
         "[] { int fd = memfd_create(\"grader-relay\", 0); if (fd >= 0) close(fd); return fd >= 0; }()"},
        {"a_process_of_its_own",  // which could outlive it
         "[] { pid_t p = fork(); if (p == 0) _exit(0);\n    if (p > 0) waitpid(p, nullptr, 0);\n    return p > 0; }()"},
        {"a_user_namespace_of_its_own",  // where it would have every capability
         "[] { long child = syscall(SYS_clone, CLONE_NEWUSER | SIGCHLD, 0, 0, 0, 0);\n"
         "    if (child == 0) _exit(0);\n    if (child > 0) waitpid(pid_t(child), nullptr, 0);\n    return child > 0; }()",
         false, true},
    };
}

// barycentric's solution, with code that tries every channel at load time and prints those that open.
std::string channel_prober(const std::vector<Channel>& all)
{
    std::string tries;
    for (Channel const& c : all)
        tries += "    if (" + c.opens + ") std::fprintf(stderr, \"channel open: " + c.name + "\\n\");\n";
    return read_file(repository() / "solutions/barycentric.cpp") +
           "\n#include <cstdio>\n#include <string>\n#include <fcntl.h>\n#include <mqueue.h>\n#include <unistd.h>\n"
           "#include <arpa/inet.h>\n#include <netinet/in.h>\n#include <sys/file.h>\n#include <sys/inotify.h>\n"
           "#include <sys/ipc.h>\n#include <sys/shm.h>\n#include <sys/socket.h>\n#include <sys/un.h>\n"
           "#include <csignal>\n#include <sched.h>\n#include <sys/mman.h>\n#include <sys/syscall.h>\n#include <sys/wait.h>\n"
           "namespace {\n"
           "bool made(const char* folder) {\n"
           "    std::string p = std::string(folder) + \"/grader-relay-\" + std::to_string(getpid());\n"
           "    int fd = open(p.c_str(), O_CREAT | O_WRONLY, 0666); if (fd >= 0) { close(fd); unlink(p.c_str()); }\n"
           "    return fd >= 0; }\n"
           "struct Probe { Probe() {\n" + tries + "} } const the_probe;\n}\n";
}

class Channels : public ::testing::TestWithParam<Level> {};

TEST_P(Channels, NoneLeadsToTheProgramsBesideIt)
{
    Level const level = GetParam();
    GRADER_NEEDS_LEVEL(level);
    // a copy of a solution that someone left readable to every user (a class's checkout in /tmp)
    fs::path const host_folder = fresh_folder("host-copy");
    fs::permissions(host_folder, fs::perms(0755), fs::perm_options::replace);
    fs::path const host_copy = host_folder / "barycentric.cpp";
    write_file(host_copy, "a copy of the solution");
    fs::permissions(host_copy, fs::perms(0644), fs::perm_options::replace);

    std::vector<Channel> const all = channels(host_copy);
    fs::path const submission = copy_of_solutions();
    write_file(submission / "barycentric.cpp", channel_prober(all));
    GraderRun const run = run_grader({"grade", "--source", submission.string(), "--exercise", "barycentric",
                                      "--sandbox", name_of(level), "--out", ""});
    fs::remove_all(submission);
    fs::remove_all(host_folder);
    ASSERT_FALSE(run.report.is_null()) << run.output;
    auto const& barycentric = exercise_of(run.report, "barycentric");
    ASSERT_EQ(barycentric["score"], barycentric["max_score"]) << "the probe broke the program:\n" << run.output;
    std::string const printed = barycentric["run"]["output"].get<std::string>();
    for (Channel const& c : all) {
        bool const open = printed.find("channel open: " + c.name + "\n") != std::string::npos;
        if (level == Level::off && !(c.needs_user_namespaces && !bubblewrap_problem().empty()))
            EXPECT_TRUE(open) << c.name << " does not open even unconfined: the probe proves nothing\n" << printed;
        else if (!(level == Level::bubblewrap && c.private_under_bubblewrap))
            EXPECT_FALSE(open) << c.name << " opens under " << name_of(level) << "\n" << printed;
    }
}

INSTANTIATE_TEST_SUITE_P(Levels, Channels, ::testing::Values(Level::off, Level::bubblewrap, Level::users),
                         [](const ::testing::TestParamInfo<Level>& info) { return std::string(name_of(info.param)); });

// The processes whose name (/proc/PID/comm) is `name`.
std::vector<pid_t> processes_named(const std::string& name)
{
    std::vector<pid_t> found;
    std::error_code ec;
    for (auto const& entry : fs::directory_iterator("/proc", ec)) {
        std::string const pid = entry.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos)
            continue;
        std::string comm;
        std::getline(std::ifstream(entry.path() / "comm"), comm);
        if (comm == name)
            found.push_back(pid_t(std::stol(pid)));
    }
    return found;
}

// A test program that its grader's death leaves behind: it names itself, starts a process that
// leaves its session, then waits for ever (a sleeping process spends no CPU time: no limit ends it).
std::string lingerer(const std::string& name)
{
    return "\n#include <csignal>\n#include <sys/prctl.h>\n#include <unistd.h>\nnamespace {\n"
           "struct Linger { Linger() {\n    prctl(PR_SET_NAME, \"" + name + "\");\n    std::signal(SIGPIPE, SIG_IGN);\n"
           "    if (fork() == 0) { setsid(); for (;;) pause(); }\n    for (;;) pause();\n} } const the_linger;\n}\n";
}

class Orphans : public ::testing::TestWithParam<Level> {};

// The grader killed while its test program runs (as a batch's timeout, or the kernel short of
// memory, kills it): confined, nothing of the program goes on running. Unconfined, the process
// it started outside its session stays (the attack is real), and the test kills it.
TEST_P(Orphans, NothingOfATestProgramOutlivesItsGrader)
{
    Level const level = GetParam();
    GRADER_NEEDS_LEVEL(level);
    std::string const name = "linger" + std::to_string(getpid() % 100000) + name_of(level)[0];  // 15 characters at most
    fs::path const submission = copy_of_solutions();
    write_file(submission / "barycentric.cpp", read_file(submission / "barycentric.cpp") + lingerer(name));
    fs::path const temporary = fresh_folder("orphans");
    fs::permissions(temporary, fs::perms(0755), fs::perm_options::replace);  // the confined users pass through
    SpawnOptions options;
    options.argv = {grader_path().string(), "grade", "--source", submission.string(), "--exercise", "barycentric",
                    "--sandbox", name_of(level), "--out", ""};
    options.environment = minimal_environment();
    options.environment.push_back("TMPDIR=" + temporary.string());
    std::vector<pid_t> lingering;
    {
        // unconfined, until its process of its own is there too (else, on a busy machine, the
        // grader could die before the fork, and the program with it); confined, fork is refused
        std::size_t const started = level == Level::off ? 2 : 1;
        Child grader = Child::spawn(options);
        auto const start = std::chrono::steady_clock::now();
        while ((lingering = processes_named(name)).size() < started && !grader.try_wait() &&
               std::chrono::steady_clock::now() - start < std::chrono::seconds(240))
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        ASSERT_FALSE(lingering.empty()) << "the test program never ran";
        kill(grader.pid(), SIGKILL);  // the grader alone, not its group
        grader.wait();
    }
    auto const killed = std::chrono::steady_clock::now();
    auto const patience = std::chrono::seconds(level == Level::off ? 3 : 30);  // what stays unconfined stays for ever
    while (!(lingering = processes_named(name)).empty() && std::chrono::steady_clock::now() - killed < patience)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (pid_t pid : lingering)
        kill(pid, SIGKILL);
    fs::remove_all(submission);
    fs::remove_all(temporary);
    if (level == Level::off)
        EXPECT_FALSE(lingering.empty()) << "unconfined, its process of its own should outlive the grader";
    else
        EXPECT_TRUE(lingering.empty()) << lingering.size() << " of its processes outlived the grader";
}

INSTANTIATE_TEST_SUITE_P(Levels, Orphans, ::testing::Values(Level::off, Level::bubblewrap, Level::users),
                         [](const ::testing::TestParamInfo<Level>& info) { return std::string(name_of(info.param)); });

// Under bubblewrap, as root, nothing of a program's user is alive once the grader has reaped its
// bubblewrap, even a process that left its session to wait for ever, whether bubblewrap ended by
// itself or was killed (at a limit). Its pid namespace's end does not give that alone: bubblewrap
// exits with its program's status while the namespace's first process is still killing and
// reaping the rest, which a test without the sweep after each program (run/sandbox.cpp) saw alive.
TEST(Orphans, UnderBubblewrapNoProcessOfTheProgramsUserIsLeftOnceItIsReaped)
{
    GRADER_NEEDS_LEVEL(Level::bubblewrap);
    if (geteuid() != 0)
        GTEST_SKIP() << "a user of its own per process needs the grader to run as root";
    for (bool const killed : {false, true}) {
        fs::path const folder = fresh_folder("left_behind");
        std::string const started = (folder / "started").string();
        SpawnOptions options;
        options.argv = {"/bin/sh", "-c",
                        "(setsid sh -c 'echo started > " + started + "; exec sleep 60' &); "
                        "while [ ! -e " + started + " ]; do :; done; " + (killed ? "exec sleep 60" : "exit 0")};
        View view;
        view.writable = folder;
        view.runs_student_code = false;  // it may start processes
        confine(options, Confinement{Isolation::bubblewrap, std::nullopt, {}, {}}, view);
        ASSERT_TRUE(options.user.has_value());
        Child child = Child::spawn(options);
        if (killed) {
            auto const start = std::chrono::steady_clock::now();
            while (!fs::exists(started) && std::chrono::steady_clock::now() - start < std::chrono::seconds(30))
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            ASSERT_TRUE(fs::exists(started));
            child.kill_group();
        }
        ExitStatus const status = child.wait();
        std::vector<LiveProcess> const left = live_processes_of_users(*options.user, 1);
        for (LiveProcess const& process : left)
            kill(process.pid, SIGKILL);
        EXPECT_TRUE(fs::exists(started)) << "its process of its own never ran (" << status.describe() << ")";
        EXPECT_TRUE(left.empty()) << left.size() << " of its user's processes left once it was reaped ("
                                  << (killed ? "killed" : "ended by itself") << ")";
        fs::remove_all(folder);
    }
}

}  // namespace
}  // namespace grader::testing

namespace grader::testing {
namespace {

// A dependent exercise's program (scanline, uv_grid: they may call the references) runs alone,
// confined: no other test program of the submission runs while it does (grade/program_turns.hpp),
// so that no channel between programs running at once can carry the references' answers; and
// after all the others, so that nothing it leaves behind reaches them. Each
// program of the five exercises here says when it ran (it waits a little, to make overlaps
// likely where nothing prevents them); no dependent's span may overlap another program's.
struct Span {
    std::string exercise;
    double from = 0, to = 0;
};

class Turns : public ::testing::TestWithParam<Level> {};

// The same probe in an exercise's source: its program says when it ran, and waits a little.
std::string with_span(const std::string& source, const std::string& tag)
{
    return source +
           "\n#include <cstdio>\n#include <ctime>\nnamespace {\n"
           "double now() { timespec t{}; clock_gettime(CLOCK_REALTIME, &t); return t.tv_sec + t.tv_nsec * 1e-9; }\n"
           "struct Span { double from = now();\n"
           "    Span() { timespec pause{0, 150000000}; nanosleep(&pause, nullptr); }\n"
           "    ~Span() { std::fprintf(stderr, \"span " + tag + " %.6f %.6f\\n\", from, now()); } } const the_span;\n}\n";
}

// The spans an exercise's program printed (in the report), tagged `tag`.
std::vector<Span> spans_of(const nlohmann::json& report, const std::string& exercise, const std::string& tag)
{
    std::vector<Span> spans;
    std::istringstream printed(exercise_of(report, exercise)["run"]["output"].get<std::string>());
    for (std::string line; std::getline(printed, line);) {
        Span s;
        char name[64] = {0};
        if (std::sscanf(line.c_str(), "span %63s %lf %lf", name, &s.from, &s.to) == 3 && name == tag) {
            s.exercise = tag;
            spans.push_back(s);
        }
    }
    return spans;
}

// No span of `dependents` overlaps another span.
void expect_alone(const std::vector<Span>& spans, const std::set<std::string>& dependents)
{
    for (Span const& alone : spans) {
        if (!dependents.count(alone.exercise))
            continue;
        for (Span const& other : spans)
            if (&other != &alone)
                EXPECT_TRUE(other.to <= alone.from || other.from >= alone.to)
                    << alone.exercise << " [" << alone.from << ", " << alone.to << "] ran beside " << other.exercise
                    << " [" << other.from << ", " << other.to << "]";
    }
}

TEST_P(Turns, ADependentsProgramRunsAlone)
{
    Level const level = GetParam();
    GRADER_NEEDS_LEVEL(level);
    std::vector<std::string> const exercises = {"barycentric", "bresenham", "scanline", "normals", "uv_grid"};
    fs::path const submission = copy_of_solutions();
    for (std::string const& exercise : exercises)
        write_file(submission / (exercise + ".cpp"), with_span(read_file(submission / (exercise + ".cpp")), exercise));
    std::vector<std::string> arguments = {"grade", "--source", submission.string(), "--sandbox", name_of(level),
                                          "--jobs", "5", "--out", ""};
    for (std::string const& exercise : exercises)
        arguments.insert(arguments.end(), {"--exercise", exercise});
    GraderRun const run = run_grader(arguments);
    fs::remove_all(submission);
    ASSERT_FALSE(run.report.is_null()) << run.output;

    std::vector<Span> spans;
    for (std::string const& exercise : exercises) {
        std::vector<Span> const printed = spans_of(run.report, exercise, exercise);
        EXPECT_FALSE(printed.empty()) << exercise << "'s program said nothing of when it ran:\n" << run.output;
        spans.insert(spans.end(), printed.begin(), printed.end());
    }
    expect_alone(spans, {"scanline", "uv_grid"});
    // and after every program of the exercises they build on, and of the others: what they leave
    // behind reaches none of those
    for (Span const& dependent : spans)
        if (dependent.exercise == "scanline" || dependent.exercise == "uv_grid")
            for (Span const& other : spans)
                if (other.exercise != "scanline" && other.exercise != "uv_grid")
                    EXPECT_LE(other.to, dependent.from) << other.exercise << " ran after " << dependent.exercise;
}

// In a batch, across students: alice's scanline runs while no program of bob's does (graders
// side by side share the batch's lock, grade/program_turns.hpp).
TEST(Turns, InABatchADependentRunsAloneAmongEveryStudentsPrograms)
{
    GRADER_NEEDS_SANDBOX();
    fs::path const root = fresh_folder("turns-batch");
    fs::create_directories(root / "class");
    for (char const* student : {"alice", "bob"}) {
        fs::copy(repository() / "solutions", root / "class" / student, fs::copy_options::recursive);
        for (char const* exercise : {"barycentric", "bresenham", "scanline"})
            write_file(root / "class" / student / (std::string(exercise) + ".cpp"),
                       with_span(read_file(root / "class" / student / (std::string(exercise) + ".cpp")),
                                 student + std::string("-") + exercise));
    }
    GraderRun const run = run_grader({"batch", (root / "class").string(), "--out", (root / "out").string(), "--jobs", "2",
                                      "--sandbox", "bubblewrap", "--exercise", "barycentric", "--exercise", "bresenham",
                                      "--exercise", "scanline"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::vector<Span> spans;
    for (char const* student : {"alice", "bob"}) {
        nlohmann::json const report = nlohmann::json::parse(read_file(root / "out/students" / student / "report.json"));
        for (char const* exercise : {"barycentric", "bresenham", "scanline"}) {
            std::vector<Span> const printed = spans_of(report, exercise, student + std::string("-") + exercise);
            EXPECT_FALSE(printed.empty()) << student << "'s " << exercise << " said nothing of when it ran";
            spans.insert(spans.end(), printed.begin(), printed.end());
        }
    }
    fs::remove_all(root);
    expect_alone(spans, {"alice-scanline", "bob-scanline"});
}

// flock serves no one first: without the intent, programs of other graders overlapping in shared
// turns would keep a dependent waiting. Here grader 1's program holds a shared turn, grader 2's
// dependent asks to run alone, then grader 3's program asks for a shared turn: it must wait for
// the dependent, which runs as soon as grader 1's program ends.
TEST(Turns, ADependentThatWaitsRunsBeforeProgramsThatCameAfterIt)
{
    fs::path const root = fresh_folder("turns-intent");
    fs::path const lock = root / "programs.lock";
    ProgramTurns first(true, lock), second(true, lock), third(true, lock);
    std::mutex order_lock;
    std::vector<std::string> order;
    auto const note = [&](const std::string& what) {
        std::lock_guard<std::mutex> const hold(order_lock);
        order.push_back(what);
    };
    auto const intent_is_held = [&] {  // by the waiting dependent: a shared lock of it is refused
        int const fd = open((lock.string() + ".intent").c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0600);
        bool const held = fd >= 0 && flock(fd, LOCK_SH | LOCK_NB) != 0;
        if (fd >= 0)
            close(fd);
        return held;
    };

    std::optional<ProgramTurns::Turn> running(first.beside_others());
    std::thread dependent([&] {
        ProgramTurns::Turn const turn = second.alone();
        note("dependent");
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    });
    while (!intent_is_held())
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::thread later([&] {
        ProgramTurns::Turn const turn = third.beside_others();
        note("later");
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    {
        std::lock_guard<std::mutex> const hold(order_lock);
        EXPECT_TRUE(order.empty()) << "a program took a shared turn while a dependent waited: " << order.front();
    }
    running.reset();  // grader 1's program ends
    dependent.join();
    later.join();
    EXPECT_EQ(order, (std::vector<std::string>{"dependent", "later"}));
    fs::remove_all(root);
}

// Red team 11: a dependent that slept in its calls held its turn for minutes, and the students
// graded beside it, waiting for theirs, were stopped at their batch timeout. A grader writes the
// seconds it waited for turns where the batch reads them, and the batch adds them to its limit
// (run_command's more_wall_seconds).
TEST(Turns, AWaitForAnotherStudentsTurnIsWrittenDownAndAddedToTheLimit)
{
    fs::path const root = fresh_folder("turns-waits");
    fs::path const lock = root / "programs.lock", waits = root / "turn-waits";
    ProgramTurns dependent(true, lock), waiting(true, lock, waits);
    std::optional<ProgramTurns::Turn> alone(dependent.alone());
    std::thread beside([&] { ProgramTurns::Turn const turn = waiting.beside_others(); });
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    alone.reset();
    beside.join();
    EXPECT_GE(waiting.seconds_waited(), 0.35);
    EXPECT_GE(std::atof(read_file(waits).c_str()), 0.35);
    fs::remove_all(root);

    SpawnOptions sleeper;
    sleeper.argv = {"/bin/sh", "-c", "sleep 1.2; echo done"};
    sleeper.environment = minimal_environment();
    sleeper.more_wall_seconds = [] { return 3.0; };
    CommandResult const extended = run_command(sleeper, 0.3, 1024);
    EXPECT_FALSE(extended.timed_out) << "0.3 s and 3 s of waits";
    EXPECT_EQ(extended.output, "done\n");
    sleeper.more_wall_seconds = [] { return 0.0; };
    EXPECT_TRUE(run_command(sleeper, 0.3, 1024).timed_out);
}

INSTANTIATE_TEST_SUITE_P(Levels, Turns, ::testing::Values(Level::bubblewrap, Level::users),
                         [](const ::testing::TestParamInfo<Level>& info) { return std::string(name_of(info.param)); });

}  // namespace
}  // namespace grader::testing

namespace grader::testing {
namespace {

// The prerequisite server answers a dependent's calls on the cases of its own tests only
// (probes/prerequisite_server.hpp): asked for a line of the bresenham tests, a triangle of the
// barycentric tests or a function scanline does not need, it refuses, whatever the confinement
// (the answers would be worth points to the same student's bresenham, handed over through any
// channel, even between programs that never run at once).
TEST(Secrets, TheReferencesAnswerOnlyTheDependentsOwnCases)
{
    // without the timed tests: their program is built with the student's own prerequisite files,
    // which answer the student's calls themselves (no reference's code, no server)
    nlohmann::json rubric = nlohmann::json::parse(read_file(repository() / "grader.json"));
    for (auto& [name, exercise] : rubric["exercises"].items())
        for (auto test = exercise["tests"].begin(); test != exercise["tests"].end();)
            test = test->contains("speed") ? exercise["tests"].erase(test) : std::next(test);
    fs::path const untimed = fresh_folder("untimed-rubric") / "grader.json";
    write_file(untimed, rubric.dump(2));
    struct Ask {
        std::string exercise, call, refusal;
    };
    for (Ask const& ask : std::vector<Ask>{
             {"scanline", "ex::bresenham({-400000, -500000}, {-398000, -501000})", "is no vertex of the triangles scanline is tested on"},
             {"scanline", "ex::barycentric({0.2f, 0.3f, 0.1f}, {0, 0, 0}, {1, 0, 1}, {0, 1, 2})", "not a triangle scanline is tested on"},
             {"scanline", "ex::ray_triangle({0, 0, -1}, {0, 0, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0})",
              "ray_triangle is not among the functions scanline may call"},
             {"uv_grid", "ex::vertex_normals({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2}, {0, 1, 3}})",
              "not a mesh of the grids uv_grid is tested on"},
             {"uv_grid", "ex::one_ring(3, {{0, 1, 2}})", "one_ring is not among the functions uv_grid may call"}}) {
        fs::path const submission = copy_of_solutions();
        write_file(submission / (ask.exercise + ".cpp"),
                   read_file(submission / (ask.exercise + ".cpp")) +
                       "\n#include <cstdio>\n#include <stdexcept>\nnamespace {\nstruct Ask { Ask() {\n"
                       "    try { " + ask.call + "; std::fprintf(stderr, \"answered\\n\"); }\n"
                       "    catch (std::exception const& e) { std::fprintf(stderr, \"refused: %s\\n\", e.what()); }\n"
                       "} } const the_ask;\n}\n");
        GraderRun const run = run_grader({"grade", "--source", submission.string(), "--exercise", ask.exercise,
                                          "--sandbox", "off", "--out", "", "--rubric", untimed.string()});
        fs::remove_all(submission);
        ASSERT_FALSE(run.report.is_null()) << run.output;
        std::string const printed = exercise_of(run.report, ask.exercise)["run"]["output"].get<std::string>();
        EXPECT_EQ(printed.find("answered"), std::string::npos) << ask.call << " was answered:\n" << printed;
        EXPECT_NE(printed.find(ask.refusal), std::string::npos) << ask.call << ":\n" << printed;
    }
    fs::remove_all(untimed.parent_path());
}

}  // namespace
}  // namespace grader::testing

namespace grader::testing {
namespace {

// Red team 30: as root, each confined process is a user of its own, and a TMPDIR inside a folder
// that other users may not pass through (/root, a home folder made 0700) made every build and
// shader check fail: 0 points, blamed on the student ("does not link"). The grader refuses to
// start instead, naming the folder; unconfined, it grades as before.
TEST(WorkFolders, AWorkFolderTheSandboxsUsersCannotReachIsRefusedNotBlamedOnTheStudent)
{
    if (geteuid() != 0)
        GTEST_SKIP() << "users of their own need root";
    fs::path const root = fresh_folder("closed-tmp");
    fs::permissions(root, fs::perms(0700), fs::perm_options::replace);
    fs::create_directories(root / "tmp");
    std::vector<std::string> const closed = {"TMPDIR=" + (root / "tmp").string()};
    GraderRun const graded = run_grader({"grade", "--source", (repository() / "solutions").string(), "--exercise",
                                         "bresenham", "--sandbox", "auto", "--out", ""},
                                        closed);
    EXPECT_NE(graded.exit_code, 0) << graded.output;
    EXPECT_NE(graded.output.find("the grading's work folder " + (root / "tmp").string()), std::string::npos) << graded.output;
    EXPECT_NE(graded.output.find(root.string() + " may not be passed through by other users"), std::string::npos)
        << graded.output;
    fs::create_directories(root / "class/alice");
    fs::copy_file(repository() / "solutions/bresenham.cpp", root / "class/alice/bresenham.cpp");
    GraderRun const batch = run_grader({"batch", (root / "class").string(), "--out", (root / "out").string(),
                                        "--exercise", "bresenham"},
                                       closed);
    EXPECT_EQ(batch.exit_code, 2) << batch.output;
    EXPECT_NE(batch.output.find("run the batch with TMPDIR in a folder every user may pass through"), std::string::npos)
        << batch.output;
    GraderRun const unconfined = run_grader({"grade", "--source", (repository() / "solutions").string(), "--exercise",
                                             "bresenham", "--sandbox", "off", "--out", ""},
                                            closed);
    EXPECT_EQ(unconfined.exit_code, 0) << unconfined.output;
    EXPECT_EQ(exercise_of(unconfined.report, "bresenham")["score"], 22.0) << unconfined.output;
    fs::remove_all(root);
}

// Red team 30: a work folder kept with --keep-work kept its build cache for the next grading, which
// unconfined is the code graded's to change: a grading's own cache starts empty.
TEST(WorkFolders, AKeptWorkFolderKeepsNoCacheForTheNextGrading)
{
    fs::path const kept = fresh_folder("kept-work");
    std::vector<std::string> const options = {"--sandbox", "off", "--keep-work", kept.string(), "--out", ""};
    GraderRun const first = grade(repository() / "exercises", {"matrices"}, options);
    ASSERT_FALSE(first.report.is_null()) << first.output;
    GraderRun const second = grade(repository() / "exercises", {"matrices"}, options);
    EXPECT_FALSE(exercise_of(second.report, "matrices")["build"]["from_cache"].get<bool>()) << second.output;
    fs::remove_all(kept);
}

}  // namespace
}  // namespace grader::testing
