#include "sandbox.hpp"

#include "files/inside_folder.hpp"
#include "process/process.hpp"
#include "process/self_restriction.hpp"
#include "run/live_processes.hpp"
#include "run/user_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <set>
#include <stdexcept>
#include <thread>

#include <sys/stat.h>
#include <unistd.h>

namespace grader {

namespace fs = std::filesystem;

namespace {

constexpr char const* bwrap = "/usr/bin/bwrap";
constexpr char const* gpu_devices[] = {"/dev/dri", "/dev/nvidia0", "/dev/nvidiactl", "/dev/nvidia-uvm",
                                       "/dev/nvidia-modeset"};
// the system: its programs and libraries, and the few files of /etc they read
constexpr char const* system_folders[] = {"/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"};
constexpr char const* system_files[] = {"/etc/ld.so.cache", "/etc/ld.so.conf", "/etc/ld.so.conf.d", "/etc/alternatives"};
constexpr char const* graphics_files[] = {"/sys", "/etc/drirc", "/etc/glvnd"};
// without bubblewrap's /dev and /proc: the devices every program may use, and what of /proc a
// program reads besides its own folder (self_restriction.hpp)
constexpr char const* common_devices[] = {"/dev/null", "/dev/zero", "/dev/full", "/dev/random", "/dev/urandom"};
constexpr char const* process_files[] = {"/proc/cpuinfo", "/proc/meminfo", "/proc/stat"};
// processes and threads a confined program may have (each may take memory_mb): a test program
// needs one, a compiler a few; llvmpipe starts a thread per core
int sandbox_processes(bool graphics) { return graphics ? 32 + 2 * int(std::thread::hardware_concurrency()) : 16; }
// a test program's open files (each may hold a file of file_bytes that no folder shows, once removed)
constexpr int open_files_of_a_test_program = 64;
// a single-process program may start nothing: itself, and under bubblewrap its two processes
constexpr int single_process_with_bubblewrap = 3;

// A uid no account uses, different for every confined process this grader starts (and, through
// the pid, from those of another grader running beside it): the grader's block of users. The
// whole pid, up to Linux's largest (2^22): with the pid modulo 2^20, two graders whose pids
// differed by 2^20 shared a block where pid_max is 4194304 (red team 11). A grading starts some
// thirty confined processes; a block holds 256, reused in turn.
constexpr unsigned users_per_grader = 0x100u;
constexpr unsigned largest_pid = 1u << 22;
unsigned first_user_of(int grader_pid) { return 0x10000000u + (unsigned(grader_pid) % largest_pid) * users_per_grader; }
unsigned fresh_user()
{
    static std::atomic<unsigned> next{0};
    return first_user_of(getpid()) + next++ % users_per_grader;
}

void add(std::vector<std::string>& argv, std::initializer_list<std::string> more) { argv.insert(argv.end(), more); }

// The namespaces, and the system read-only: no network, its own processes, no user namespace
// inside, a small /tmp of its own (its scratch) and a read-only /dev.
std::vector<std::string> system_arguments(std::size_t scratch_bytes, bool graphics, bool processes)
{
    std::vector<std::string> argv = {bwrap, "--unshare-net", "--unshare-pid", "--unshare-ipc", "--unshare-uts",
                                     "--unshare-cgroup-try", "--unshare-user", "--disable-userns", "--uid", "65534",
                                     "--gid", "65534", "--die-with-parent", "--new-session", "--info-fd", "6"};
    for (char const* folder : system_folders) {
        std::error_code ec;
        if (fs::is_symlink(folder, ec))  // merged /usr: /lib -> usr/lib
            add(argv, {"--symlink", fs::read_symlink(folder, ec).string(), folder});
        else if (fs::is_directory(folder, ec))
            add(argv, {"--ro-bind", folder, folder});
    }
    for (char const* file : system_files)
        add(argv, {"--ro-bind-try", file, file});
    add(argv, {"--dev", "/dev"});
    if (processes)
        add(argv, {"--proc", "/proc"});
    add(argv, {"--size", std::to_string(scratch_bytes), "--tmpfs", "/tmp"});
    if (graphics) {
        for (char const* file : graphics_files)
            add(argv, {"--ro-bind-try", file, file});
        for (char const* device : gpu_devices)
            add(argv, {"--dev-bind-try", device, device});
    }
    add(argv, {"--remount-ro", "/dev"});
    return argv;
}

// What the sandbox shows of the host: the system folders (through their links) and what it binds.
bool shown_by_the_system(const fs::path& path)
{
    for (char const* folder : system_folders) {
        std::error_code ec;
        if (inside_folder(path, fs::weakly_canonical(folder, ec)) || inside_folder(path, folder))
            return true;
    }
    return false;
}

std::string full_path(const fs::path& path) { return fs::absolute(path).lexically_normal().string(); }

std::vector<std::string> bubblewrap_arguments(const Confinement& confinement, const View& view)
{
    std::vector<std::string> argv = system_arguments(view.scratch_bytes, view.graphics, view.sees_processes);
    // the channels its namespaces leave (a lock or a file event on a file every sandbox shows): seccomp's
    add(argv, {"--seccomp", std::to_string(bubblewrap_seccomp_fd)});
    for (fs::path const& secret : confinement.masked)  // before the binds inside them
        if (fs::is_directory(secret) && shown_by_the_system(full_path(secret)))
            add(argv, {"--perms", "0555", "--size", "4096", "--tmpfs", full_path(secret)});
    for (fs::path const& path : confinement.public_paths)
        if (fs::exists(path))
            add(argv, {"--ro-bind", full_path(path), full_path(path)});
    for (fs::path const& path : view.read_only)
        add(argv, {"--ro-bind", full_path(path), full_path(path)});
    if (!view.writable.empty())
        add(argv, {"--bind", full_path(view.writable), full_path(view.writable)});
    add(argv, {"--chdir", view.starts_in_writable ? full_path(view.writable) : "/tmp", "--"});
    return argv;
}

// Hands `folder` to `user`, so that the process may write in it (what it holds stays the grader's).
void hand_over(const fs::path& folder, unsigned user, std::optional<unsigned> group)
{
    if (chown(folder.c_str(), user, group.value_or(user)) != 0 || chmod(folder.c_str(), 0700) != 0)
        throw std::runtime_error("cannot hand " + folder.string() + " to the sandbox's user");
}

// Where there is no bubblewrap: the same allow-list, which the process enforces on itself
// (Landlock where the kernel has it), and no channel to the processes beside it (seccomp).
std::shared_ptr<const PreparedRestriction> allow_list(const Confinement& confinement, const View& view,
                                                       const fs::path& scratch)
{
    SelfRestriction what;
    auto const add_all = [](std::vector<std::string>& to, const auto& paths) {
        for (auto const& path : paths)
            to.push_back(full_path(path));
    };
    add_all(what.readable, system_folders);
    add_all(what.readable, system_files);
    add_all(what.readable, process_files);
    add_all(what.readable, confinement.public_paths);
    add_all(what.readable, view.read_only);
    add_all(what.devices, common_devices);
    if (view.graphics) {
        add_all(what.readable, graphics_files);
        add_all(what.devices, gpu_devices);
    }
    for (fs::path const& folder : {view.writable, scratch})
        if (!folder.empty())
            what.writable.push_back(full_path(folder));
    what.may_start_processes = !view.runs_student_code;  // a compiler runs its passes; a test program is one process
    return std::make_shared<const PreparedRestriction>(prepare(std::move(what)));
}

}  // namespace

const SandboxSupport& SandboxSupport::detect()
{
    static SandboxSupport const support = [] {
        SandboxSupport s;
        s.separate_users = geteuid() == 0;
        std::set<unsigned> groups;
        for (char const* device : gpu_devices) {
            std::error_code ec;
            if (fs::is_directory(device, ec))
                for (auto const& entry : fs::directory_iterator(device, ec))
                    if (struct stat st{}; stat(entry.path().c_str(), &st) == 0)
                        groups.insert(st.st_gid);
            if (struct stat st{}; stat(device, &st) == 0 && !S_ISDIR(st.st_mode))
                groups.insert(st.st_gid);
        }
        groups.erase(0);
        s.gpu_groups.assign(groups.begin(), groups.end());
        return s;
    }();
    return support;
}

const std::string& bubblewrap_problem()
{
    static std::string const problem = []() -> std::string {
        if (!fs::exists(bwrap))
            return "bubblewrap is not installed (Debian's package bubblewrap)";
        SpawnOptions probe;
        probe.argv = system_arguments(1 << 20, false, true);
        add(probe.argv, {"--", "/bin/true"});
        probe.environment = minimal_environment();
        probe.bubblewrap = true;
        if (SandboxSupport::detect().separate_users)
            probe.user = fresh_user();
        try {
            CommandResult const r = run_command(probe, 20, 4096);
            return r.succeeded() ? "" : "bubblewrap cannot make its namespaces here (user namespaces disabled?): " + r.output;
        } catch (std::exception const& e) {
            return e.what();
        }
    }();
    return problem;
}

Isolation choose_isolation(const std::string& requested, bool bubblewrap_tried)
{
    SandboxSupport const& here = SandboxSupport::detect();
    if (requested == "off" || requested == "none")
        return Isolation::none;
    if (requested == "users") {
        if (!here.separate_users)
            throw std::runtime_error("--sandbox users: a user of its own per process needs the grader to run as root");
        return Isolation::users;
    }
    if (requested == "on" || requested == "bubblewrap") {
        if (!bubblewrap_tried && !bubblewrap_problem().empty())
            throw std::runtime_error("--sandbox " + requested + ": " + bubblewrap_problem());
        return Isolation::bubblewrap;
    }
    if (requested == "auto")
        return bubblewrap_problem().empty() ? Isolation::bubblewrap
                                            : here.separate_users ? Isolation::users : Isolation::none;
    throw std::runtime_error("--sandbox " + requested + ": expected auto, on, bubblewrap, users or off");
}

std::string describe(Isolation isolation)
{
    SandboxSupport const& here = SandboxSupport::detect();
    switch (isolation) {
    case Isolation::bubblewrap:
        return std::string("bubblewrap") + (here.separate_users ? ", a user of its own per process" : "") +
               ": no network, its own processes, a file system of the system's programs and libraries, the "
               "harness's public files and the submission's own, a private /tmp of bounded size, no socket, IPC, "
               "file lock or file event (seccomp)" +
               (here.separate_users ? ", at most " + std::to_string(sandbox_processes(false)) +
                                          " processes (a program that renders " + std::to_string(sandbox_processes(true)) +
                                          "), a timed program none but itself"
                                    : "");
    case Isolation::users:
        return "a user of its own per process, without bubblewrap: its own session, a clean environment, the grader's "
               "folders closed to it but for the public files and its exercise's, " +
               (landlock_version() > 0
                    ? "an allow-list of the file system that it enforces on itself (" + describe_landlock() +
                          ": the system's programs and libraries, the public files, its exercise's and its scratch; "
                          "nothing else of the host" +
                          (landlock_version() >= 6 ? ", no signal and no abstract Unix socket outside itself" : "") + "), "
                    : "no allow-list of the file system (" + describe_landlock() +
                          "): what the host leaves readable to every user stays within its reach, ") +
               "no socket, IPC, file lock, file event or memory file (seccomp), a test program no process but its threads, "
               "killed with the grader that started it, every process it left killed after each program" +
               (landlock_version() > 0 ? std::string()
                                       : std::string(", and its files in the folders every user may write removed"));
    case Isolation::none:
        return "process limits only (no sandbox: --sandbox auto or on to confine)";
    }
    return "";
}

void confine(SpawnOptions& options, const Confinement& confinement, const View& view)
{
    Isolation const isolation = confinement.isolation;
    SandboxSupport const& here = SandboxSupport::detect();
    bool const bubblewrap = isolation == Isolation::bubblewrap;
    fs::path const scratch = bubblewrap ? fs::path("/tmp") : view.scratch.empty() ? view.writable : view.scratch;
    if (!bubblewrap && !view.scratch.empty())
        fs::create_directories(view.scratch);
    options.working_directory = bubblewrap ? fs::path() : view.starts_in_writable ? view.writable : scratch;
    set_variable(options.environment, "HOME", scratch.string());
    set_variable(options.environment, "TMPDIR", scratch.string());
    if (view.runs_student_code)
        options.limits.open_files = open_files_of_a_test_program;
    if (isolation == Isolation::none)
        return;

    if (bubblewrap) {
        std::vector<std::string> wrapped = bubblewrap_arguments(confinement, view);
        wrapped.insert(wrapped.end(), options.argv.begin(), options.argv.end());
        options.argv = wrapped;
        options.bubblewrap = true;
        SelfRestriction filter_alone;  // its seccomp filter alone: bubblewrap makes the rest
        filter_alone.may_start_processes = !view.runs_student_code;
        options.restriction = std::make_shared<const PreparedRestriction>(prepare(filter_alone));
    }
    else
        options.restriction = allow_list(confinement, view, scratch);
    if (!here.separate_users)
        return;
    unsigned const user = fresh_user();
    options.user = user;
    options.groups = view.graphics ? here.gpu_groups : std::vector<unsigned>{};
    if (confinement.group)
        options.groups.push_back(*confinement.group);
    options.limits.processes =
        view.single_process ? (bubblewrap ? single_process_with_bubblewrap : 1) : sandbox_processes(view.graphics);
    if (!view.writable.empty())
        hand_over(view.writable, user, confinement.group);
    for (fs::path const& folder : view.writable_inside)
        hand_over(folder, user, confinement.group);
    if (!bubblewrap && !view.scratch.empty())
        hand_over(view.scratch, user, confinement.group);
    // under bubblewrap its /tmp, /dev/shm and IPC were its own; under Landlock it wrote nowhere but
    // its scratch, and seccomp let it make no IPC object: then there is nothing to sweep
    bool const may_leave_files = !bubblewrap && view.runs_student_code && landlock_version() == 0;
    options.after_exit = [user, may_leave_files](int) {
        bool const none_left = kill_every_process_of(user);
        if (may_leave_files) {
            if (none_left)  // else its files stay (the disk check bounds them)
                remove_temporary_files_of(user);
            remove_ipc_objects_of(user);
        }
    };
}

void kill_what_a_grader_left(int grader_pid)
{
    if (geteuid() != 0)
        return;
    std::set<unsigned> users;
    for (LiveProcess const& process : live_processes_of_users(first_user_of(grader_pid), users_per_grader))
        users.insert(process.user);
    for (unsigned const user : users)
        kill_every_process_of(user);
}

namespace {

// The grader's, readable by the group (or by all without one), writable by none of them.
void settle(const fs::path& path, std::optional<unsigned> group)
{
    struct stat st{};
    if (lstat(path.c_str(), &st) != 0 || S_ISLNK(st.st_mode))
        return;
    if (geteuid() == 0)
        [[maybe_unused]] int const r = lchown(path.c_str(), 0, group.value_or(0));
    bool const searchable = S_ISDIR(st.st_mode) || (st.st_mode & S_IXUSR);
    mode_t const readable = group ? (S_IRGRP | (searchable ? S_IXGRP : 0))
                                  : (S_IRGRP | S_IROTH | (searchable ? S_IXGRP | S_IXOTH : 0));
    chmod(path.c_str(), (st.st_mode & S_IRWXU) | S_IRUSR | S_IWUSR | readable);
}

}  // namespace

void take_back(const fs::path& folder, std::optional<unsigned> group)
{
    settle(folder, group);
    std::error_code ec;
    for (auto const& entry : fs::recursive_directory_iterator(folder, ec))
        settle(entry.path(), group);
}

void make_grading_folder(const fs::path& folder, std::optional<unsigned> group)
{
    fs::create_directories(folder);
    settle(folder, group);
}

std::optional<unsigned> fresh_grading_group()
{
    if (geteuid() != 0)
        return std::nullopt;
    return fresh_user();  // an id no account uses, as a group
}
}  // namespace grader
