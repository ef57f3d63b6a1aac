// The confinement of the processes that hold student code: the compiler that reads the student's
// files, the linker, and the test program that runs them. An allow-list: a confined process sees
// the system's programs and libraries (read-only), the harness's public files (the exercises'
// headers, the precompiled header, the test-program libraries, the harness's shaders), the files
// its step needs, and a scratch space; nothing else of the repository, the build, the grader's
// work folder, another submission or the host.
//
// Three levels, from the strongest (README, "Isolation"):
//   bubblewrap  namespaces of its own (no network, its own processes, a file system made of the
//               allow-list, a private /tmp of bounded size as its scratch); as root also a user
//               of its own per process;
//   users       as root where bubblewrap cannot run (a container without user namespaces): a
//               user of its own per process, a session of its own, the grader's folders closed to
//               other users but for the public files (folder_access.hpp), the same allow-list
//               enforced by the process on itself where the kernel has Landlock, no socket, IPC,
//               file lock or file event (seccomp: no channel to the programs beside it), every
//               process of that user killed when the program ends, its files in /tmp and /dev/shm
//               removed;
//   none        process limits only (a student's own machine).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grader {

enum class Isolation { none, users, bubblewrap };

// What this machine allows, found once per process.
struct SandboxSupport {
    bool separate_users = false;             // the grader is root: each process may get a user of its own
    std::vector<unsigned> gpu_groups;        // the groups that may open the GPU's device files
    static const SandboxSupport& detect();
};

// Why bubblewrap cannot make its namespaces here (user namespaces disabled, not installed), or
// empty when it can: tried once per process, when first asked (some tens of milliseconds, which
// `--sandbox off` and `users` do not pay).
const std::string& bubblewrap_problem();

// The isolation `--sandbox VALUE` asks for: auto, the strongest that works here; on or bubblewrap;
// users; off. Throws std::runtime_error saying why when the level asked for cannot be had.
// `bubblewrap_tried`: the caller has seen bubblewrap work here (grader batch, for its graders),
// so on or bubblewrap is not tried again.
Isolation choose_isolation(const std::string& requested, bool bubblewrap_tried = false);
std::string describe(Isolation isolation);  // what the report's `isolation` says

// What one confined process sees and may do besides the system and the public files.
struct View {
    std::vector<std::filesystem::path> read_only;  // files or folders, seen at their own paths
    std::filesystem::path writable;                // a folder it may write (a compiler's output), or none
    std::vector<std::filesystem::path> writable_inside;  // folders in `writable` it may write too (a
                                                          // compiler's, one per file it compiles)
    std::filesystem::path scratch;                 // a host folder for its scratch space where there is no
                                                   // bubblewrap (then its /tmp is); made and handed over here
    std::size_t scratch_bytes = std::size_t(64) << 20;
    bool graphics = false;        // it may open the GPU
    bool single_process = false;  // it may start no other process or thread (a timed program; needs root)
    bool runs_student_code = true;  // false for the compiler and the linker: nothing of theirs can outlive them
    bool starts_in_writable = false;  // its working folder is `writable` (else the scratch)
    bool sees_processes = true;     // under bubblewrap, a /proc of its own (the compiler has none: the
                                    // numbers of the processes of its run would tell its object what ran before)
};

struct Confinement {
    Isolation isolation = Isolation::none;
    // as root: a group of the exercise's own, that all its confined processes have and that alone
    // may enter its work folders (another exercise's, another submission's, are closed to them)
    std::optional<unsigned> group;
    std::vector<std::filesystem::path> public_paths;  // the harness's public files and folders
    std::vector<std::filesystem::path> masked;        // secret folders that must look empty where the
                                                      // allow-list would show them (a build under /usr)
};

struct SpawnOptions;
// Confines the child of `options` (its argv, user, limits, working folder, HOME and TMPDIR);
// with Isolation::none, only the working folder and HOME/TMPDIR are set, to the scratch.
void confine(SpawnOptions& options, const Confinement& confinement, const View& view);

// Once the grader of that pid has ended, however it ended (a batch's timeout kills it): every
// process of the users it gave its confined processes, killed (root only; nothing otherwise).
void kill_what_a_grader_left(int grader_pid);

// Gives `folder` (and what it holds) back to the grader's user, unwritable by the confined ones:
// after a confined step wrote it, nothing that runs later may change it. With the grading's
// group, the group may read it and others nothing; without, every user may read it.
void take_back(const std::filesystem::path& folder, std::optional<unsigned> group = std::nullopt);

// A folder of the grading's: the grader's, open to the group (or to every user without one).
void make_grading_folder(const std::filesystem::path& folder, std::optional<unsigned> group);

// A group for one exercise's grading, as root (none otherwise).
std::optional<unsigned> fresh_grading_group();

}  // namespace grader
