#include "self_restriction.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sched.h>
#include <linux/filter.h>
#include <linux/landlock.h>
#include <linux/seccomp.h>
#include <seccomp.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace grader {

namespace {

// Landlock's rights and scopes of later ABIs than the system's headers may know (the kernel's
// include/uapi/linux/landlock.h)
constexpr std::uint64_t fs_refer = 1ULL << 13;     // ABI 2
constexpr std::uint64_t fs_truncate = 1ULL << 14;  // ABI 3
constexpr std::uint64_t fs_ioctl_dev = 1ULL << 15; // ABI 5
constexpr std::uint64_t scope_abstract_unix_socket = 1ULL << 0, scope_signal = 1ULL << 1;  // ABI 6
constexpr std::uint64_t fs_abi_1 = (1ULL << 13) - 1;  // execute ... make_sym

constexpr std::uint64_t read_and_run = LANDLOCK_ACCESS_FS_EXECUTE | LANDLOCK_ACCESS_FS_READ_FILE | LANDLOCK_ACCESS_FS_READ_DIR;
constexpr std::uint64_t use_device = LANDLOCK_ACCESS_FS_READ_FILE | LANDLOCK_ACCESS_FS_WRITE_FILE | fs_truncate | fs_ioctl_dev;
// the rights a rule on a file (not a folder) may hold
constexpr std::uint64_t on_a_file = LANDLOCK_ACCESS_FS_EXECUTE | LANDLOCK_ACCESS_FS_WRITE_FILE |
                                    LANDLOCK_ACCESS_FS_READ_FILE | fs_truncate | fs_ioctl_dev;

struct RulesetAttributes {  // struct landlock_ruleset_attr as of ABI 6
    std::uint64_t handled_access_fs = 0, handled_access_net = 0, scoped = 0;
};

// What no test program needs and every relay would: sockets, IPC, locks, file events, key rings,
// the ring that runs system calls unseen (io_uring), and what reaches into another process. A
// pair of sockets too: a descriptor sent over it and not yet taken back is held in no process's
// table (red team 52 kept 240 MiB of removed files so, past the scratch limit, unseen).
constexpr int denied_calls[] = {
    SCMP_SYS(socket),        SCMP_SYS(socketpair),      SCMP_SYS(shmget),        SCMP_SYS(msgget),
    SCMP_SYS(semget),        SCMP_SYS(mq_open),       SCMP_SYS(flock),           SCMP_SYS(inotify_init),  SCMP_SYS(inotify_init1),
    SCMP_SYS(fanotify_init), SCMP_SYS(add_key),         SCMP_SYS(request_key),   SCMP_SYS(keyctl),
    SCMP_SYS(io_uring_setup), SCMP_SYS(io_uring_enter), SCMP_SYS(io_uring_register), SCMP_SYS(ptrace),
    SCMP_SYS(process_vm_readv), SCMP_SYS(process_vm_writev), SCMP_SYS(pidfd_getfd), SCMP_SYS(perf_event_open),
    SCMP_SYS(bpf),           SCMP_SYS(userfaultfd),     SCMP_SYS(unshare),       SCMP_SYS(setns),
    SCMP_SYS(mount),         SCMP_SYS(pivot_root),      SCMP_SYS(name_to_handle_at), SCMP_SYS(open_by_handle_at),
    // memory files: their pages are counted by no limit (not the address space: they need not be
    // mapped; not the disk)
    SCMP_SYS(memfd_create),  SCMP_SYS(memfd_secret)};
// What starts a process (not a thread): a test program starts none, so that nothing of it can
// outlive it once its one process is killed (it dies with the grader: process.cpp)
constexpr int process_calls[] = {SCMP_SYS(fork), SCMP_SYS(vfork)};
constexpr unsigned long namespace_flags[] = {CLONE_NEWUSER, CLONE_NEWNS,  CLONE_NEWNET,   CLONE_NEWPID,
                                            CLONE_NEWIPC,  CLONE_NEWUTS, CLONE_NEWCGROUP};
// fcntl's record locks, which another process can see
constexpr int lock_commands[] = {F_SETLK, F_SETLKW, F_GETLK, F_OFD_SETLK, F_OFD_SETLKW, F_OFD_GETLK};

std::vector<unsigned char> make_filter(bool may_start_processes)
{
    scmp_filter_ctx const context = seccomp_init(SCMP_ACT_ALLOW);  // a foreign architecture's call: killed
    if (!context)
        throw std::runtime_error("seccomp_init failed");
    bool ok = true;
    for (int call : denied_calls)
        ok = ok && seccomp_rule_add(context, SCMP_ACT_ERRNO(EACCES), call, 0) == 0;
    for (int command : lock_commands)
        ok = ok && seccomp_rule_add(context, SCMP_ACT_ERRNO(EACCES), SCMP_SYS(fcntl), 1,
                                    SCMP_A1(SCMP_CMP_EQ, scmp_datum_t(command))) == 0;
    // no namespace of its own (a user namespace would give it capabilities there): clone's flags
    // are checked; clone3 hides them in memory, so it is refused as if the kernel had none, and
    // the C library falls back to clone
    for (unsigned long flag : namespace_flags)
        ok = ok && seccomp_rule_add(context, SCMP_ACT_ERRNO(EPERM), SCMP_SYS(clone), 1,
                                    SCMP_A0(SCMP_CMP_MASKED_EQ, scmp_datum_t(flag), scmp_datum_t(flag))) == 0;
    ok = ok && seccomp_rule_add(context, SCMP_ACT_ERRNO(ENOSYS), SCMP_SYS(clone3), 0) == 0;
    if (!may_start_processes) {
        for (int call : process_calls)
            ok = ok && seccomp_rule_add(context, SCMP_ACT_ERRNO(EPERM), call, 0) == 0;
        ok = ok && seccomp_rule_add(context, SCMP_ACT_ERRNO(EPERM), SCMP_SYS(clone), 1,
                                    SCMP_A0(SCMP_CMP_MASKED_EQ, scmp_datum_t(CLONE_THREAD), 0)) == 0;
        // and a thread shares the process's files: one with a table of its own would hold files
        // that the process's /proc/PID/fd does not list (red team 51: 240 MiB of removed files
        // past the scratch limit), as the disk watch reads it (run/disk_use.hpp)
        ok = ok && seccomp_rule_add(context, SCMP_ACT_ERRNO(EPERM), SCMP_SYS(clone), 1,
                                    SCMP_A0(SCMP_CMP_MASKED_EQ, scmp_datum_t(CLONE_FILES), 0)) == 0;
    }
    ok = ok && seccomp_attr_set(context, SCMP_FLTATR_CTL_NNP, 0) == 0;  // the child sets no_new_privs itself
    int ends[2];
    ok = ok && pipe2(ends, O_CLOEXEC) == 0;
    std::vector<unsigned char> program;
    if (ok) {
        ok = seccomp_export_bpf(context, ends[1]) == 0;
        close(ends[1]);
        unsigned char buffer[4096];
        for (ssize_t n; ok && (n = read(ends[0], buffer, sizeof buffer)) > 0;)
            program.insert(program.end(), buffer, buffer + n);
        close(ends[0]);
    }
    seccomp_release(context);
    if (!ok || program.empty() || program.size() % sizeof(sock_filter) != 0)
        throw std::runtime_error("cannot make the seccomp filter of a confined process");
    return program;
}

const std::vector<unsigned char>& filter(bool may_start_processes)
{
    static std::vector<unsigned char> const starting = make_filter(true), alone = make_filter(false);
    return may_start_processes ? starting : alone;
}

std::uint64_t handled_files(int abi)
{
    if (abi < 1)
        return 0;
    return fs_abi_1 | (abi >= 2 ? fs_refer : 0) | (abi >= 3 ? fs_truncate : 0) | (abi >= 5 ? fs_ioctl_dev : 0);
}

// In the child, before exec: one rule giving `access` (of what is handled) beneath `path`; a path that is not
// there is skipped.
int allow(int ruleset, char const* path, std::uint64_t access, std::uint64_t handled) noexcept
{
    int const fd = open(path, O_PATH | O_CLOEXEC);
    if (fd < 0)
        return 0;
    struct stat st{};
    landlock_path_beneath_attr rule{};
    rule.parent_fd = fd;
    rule.allowed_access = access & handled;
    if (fstat(fd, &st) == 0 && !S_ISDIR(st.st_mode))
        rule.allowed_access &= on_a_file;
    int const r = syscall(SYS_landlock_add_rule, ruleset, LANDLOCK_RULE_PATH_BENEATH, &rule, 0);
    int const e = errno;
    close(fd);
    return r == 0 ? 0 : e;
}

}  // namespace

int landlock_version()
{
    static int const version = [] {
        long const abi = syscall(SYS_landlock_create_ruleset, nullptr, 0, LANDLOCK_CREATE_RULESET_VERSION);
        return abi > 0 ? int(abi) : 0;
    }();
    return version;
}

std::string describe_landlock()
{
    if (landlock_version() > 0)
        return "Landlock ABI " + std::to_string(landlock_version());
    return "no Landlock (the kernel has none, or a container's filter forbids it)";
}

PreparedRestriction prepare(SelfRestriction what)
{
    PreparedRestriction prepared;
    prepared.what = std::move(what);
    prepared.handled_files = handled_files(landlock_version());
    prepared.scoped = landlock_version() >= 6 ? scope_abstract_unix_socket | scope_signal : 0;
    prepared.filter = filter(prepared.what.may_start_processes);  // made at its first use, before any child that needs it
    return prepared;
}

int filter_file(const PreparedRestriction& restriction)
{
    int const fd = memfd_create("seccomp-filter", MFD_CLOEXEC);
    if (fd < 0)
        return -1;
    std::size_t done = 0;
    while (done < restriction.filter.size()) {
        ssize_t const n = write(fd, restriction.filter.data() + done, restriction.filter.size() - done);
        if (n <= 0) {
            int const e = errno;
            close(fd);
            errno = e;
            return -1;
        }
        done += std::size_t(n);
    }
    lseek(fd, 0, SEEK_SET);
    return fd;
}

int restrict_self(const PreparedRestriction& restriction) noexcept
{
    if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0)
        return errno;
    if (restriction.handled_files != 0) {
        RulesetAttributes attributes;
        attributes.handled_access_fs = restriction.handled_files;
        attributes.scoped = restriction.scoped;
        std::size_t const size = restriction.scoped ? sizeof attributes : sizeof attributes.handled_access_fs;
        int const ruleset = int(syscall(SYS_landlock_create_ruleset, &attributes, size, 0));
        if (ruleset < 0)
            return errno;
        int e = 0;
        std::uint64_t const handled = restriction.handled_files;
        for (std::string const& path : restriction.what.readable)
            e = e ? e : allow(ruleset, path.c_str(), read_and_run, handled);
        for (std::string const& path : restriction.what.writable)
            e = e ? e : allow(ruleset, path.c_str(), handled, handled);
        for (std::string const& path : restriction.what.devices)
            e = e ? e : allow(ruleset, path.c_str(), use_device, handled);
        e = e ? e : allow(ruleset, "/proc/self", read_and_run & ~LANDLOCK_ACCESS_FS_EXECUTE, handled);  // its own, here in the child
        if (e == 0 && syscall(SYS_landlock_restrict_self, ruleset, 0) != 0)
            e = errno;
        close(ruleset);
        if (e)
            return e;
    }
    sock_fprog program{};
    program.len = static_cast<unsigned short>(restriction.filter.size() / sizeof(sock_filter));
    program.filter = reinterpret_cast<sock_filter*>(const_cast<unsigned char*>(restriction.filter.data()));
    if (prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &program, 0, 0) != 0)
        return errno;
    return 0;
}

}  // namespace grader
