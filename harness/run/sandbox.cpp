#include "sandbox.hpp"

#include "process/process.hpp"

#include <atomic>
#include <set>
#include <stdexcept>

#include <sys/stat.h>
#include <unistd.h>

namespace grader {

namespace fs = std::filesystem;

namespace {

constexpr char const* bwrap = "/usr/bin/bwrap";
constexpr char const* gpu_devices[] = {"/dev/dri", "/dev/nvidia0", "/dev/nvidiactl", "/dev/nvidia-uvm",
                                       "/dev/nvidia-modeset"};
constexpr char const* scratch_memory = "134217728";  // bytes, for /tmp and /dev/shm each
constexpr int sandbox_processes = 256;  // threads count too: llvmpipe starts one per core

// A uid no account uses, different for every sandboxed process this grader starts (and, through
// the pid, from those of another grader running beside it).
unsigned fresh_user()
{
    static std::atomic<unsigned> next{0};
    return 0x10000000u + (unsigned(getpid()) % 0x100000u) * 0x400u + next++ % 0x400u;
}

// Hands `folder` (recursively) to `user`, so that the sandbox may write it.
void hand_over(const fs::path& folder, unsigned user)
{
    [[maybe_unused]] int const r = chown(folder.c_str(), user, user);
    for (auto const& entry : fs::recursive_directory_iterator(folder))
        [[maybe_unused]] int const e = lchown(entry.path().c_str(), user, user);
}

// Everything but what to hide and where to write: the root read-only, /dev and /proc of its own,
// a small private /tmp and /dev/shm (memory, so bounded), namespaces of its own but the mounts'
// user, and no further user namespaces inside.
std::vector<std::string> base_arguments()
{
    std::vector<std::string> argv = {bwrap, "--ro-bind", "/", "/", "--dev", "/dev", "--proc", "/proc",
                                     "--size", scratch_memory, "--tmpfs", "/tmp",
                                     "--size", scratch_memory, "--tmpfs", "/dev/shm"};
    for (char const* device : gpu_devices)
        argv.insert(argv.end(), {"--dev-bind-try", device, device});  // a GPU, where there is one
    argv.insert(argv.end(), {"--remount-ro", "/dev", "--unshare-net", "--unshare-pid", "--unshare-ipc", "--unshare-uts",
                             "--unshare-cgroup-try", "--unshare-user", "--disable-userns", "--uid", "65534", "--gid",
                             "65534", "--die-with-parent", "--new-session"});
    return argv;
}

}  // namespace

const Sandbox& Sandbox::detect()
{
    static Sandbox const sandbox = [] {
        Sandbox s;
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
        if (!fs::exists(bwrap)) {
            s.unavailable_because = "bubblewrap is not installed (Debian's package bubblewrap)";
            return s;
        }
        SpawnOptions probe;
        probe.argv = base_arguments();
        probe.argv.insert(probe.argv.end(), {"--", "/bin/true"});
        probe.environment = minimal_environment();
        if (s.separate_users)
            probe.user = fresh_user();
        try {
            CommandResult const r = run_command(probe, 20, 4096);
            s.available = r.succeeded();
            if (!s.available)
                s.unavailable_because = "bubblewrap cannot make its namespaces here (user namespaces disabled?): " + r.output;
        } catch (std::exception const& e) {
            s.unavailable_because = e.what();
        }
        return s;
    }();
    return sandbox;
}

std::string Sandbox::description() const
{
    if (!available)
        return "none (" + unavailable_because + ")";
    return std::string("bubblewrap") + (separate_users ? ", a user of its own per process" : "") +
           ": no network, its own processes, a read-only file system, the solutions, the reference observations and "
           "programs and the other submissions hidden, a private scratch folder" +
           (separate_users ? ", at most " + std::to_string(sandbox_processes) + " processes" : "");
}

std::vector<std::string> Sandbox::wrap(const std::vector<std::string>& argv, const fs::path& writable,
                                       const std::vector<fs::path>& hidden, const std::vector<fs::path>& shown) const
{
    std::vector<std::string> wrapped = base_arguments();
    for (fs::path const& path : shown) {
        std::string const where = fs::absolute(path).lexically_normal().string();
        if (where.rfind("/tmp/", 0) == 0 || where.rfind("/dev/shm/", 0) == 0)
            wrapped.insert(wrapped.end(), {"--ro-bind", where, where});
    }
    for (fs::path const& path : hidden) {
        std::string const where = fs::absolute(path).string();
        if (fs::is_directory(path))
            wrapped.insert(wrapped.end(), {"--perms", "0555", "--size", "4096", "--tmpfs", where});
        else if (fs::exists(path))
            wrapped.insert(wrapped.end(), {"--ro-bind", "/dev/null", where});
    }
    wrapped.insert(wrapped.end(), {"--bind", fs::absolute(writable).string(), fs::absolute(writable).string(), "--chdir",
                                   fs::absolute(writable).string(), "--"});
    wrapped.insert(wrapped.end(), argv.begin(), argv.end());
    return wrapped;
}

void confine(SpawnOptions& options, const Confinement& confinement, const fs::path& writable)
{
    if (!confinement.enabled)
        return;
    Sandbox const& sandbox = Sandbox::detect();
    if (!sandbox.available)
        throw std::runtime_error("the sandbox is not available: " + sandbox.unavailable_because);
    options.argv = sandbox.wrap(options.argv, writable, confinement.hidden, confinement.shown);
    options.working_directory.clear();  // bubblewrap enters it (--chdir)
    options.signal_in_exit_code = true;
    if (sandbox.separate_users) {
        options.user = fresh_user();
        options.groups = sandbox.gpu_groups;
        options.limits.processes = sandbox_processes;
        hand_over(writable, *options.user);
    }
}

}  // namespace grader
