// The isolation a submission's processes (its compiler and its test program) run under, when
// asked for (batch grading asks by default): bubblewrap with no network (a namespace with only
// loopback), its own process, IPC and host namespaces, the whole file system read-only, the
// harness's secrets (solutions/, the reference observations and programs) and the class's other
// submissions replaced by empty ones, a private /tmp, and the exercise's scratch folder the only
// one it may write. When the grader runs as root, each sandboxed process runs as a user of its
// own (an unused uid), so that a limit on processes counts that sandbox's alone: a fork bomb stops
// there and touches no other exercise.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct Sandbox {
    bool available = false;
    bool separate_users = false;      // the grader is root: each sandbox gets a uid of its own
    std::vector<unsigned> gpu_groups;  // the groups that may open the GPU's device files
    std::string unavailable_because;  // when not available

    // Detected once per process: bubblewrap is installed and can make its namespaces here.
    static const Sandbox& detect();
    // What the report says was in force.
    std::string description() const;
    // argv run inside the sandbox; `writable` is the only folder it may write, `hidden` are
    // folders it sees empty and files it sees empty, `shown` folders it sees read-only even
    // where its private /tmp would cover them (a harness built under /tmp).
    std::vector<std::string> wrap(const std::vector<std::string>& argv, const std::filesystem::path& writable,
                                  const std::vector<std::filesystem::path>& hidden,
                                  const std::vector<std::filesystem::path>& shown = {}) const;
};

// What a stage needs to confine a child: whether to, and what to hide.
struct Confinement {
    bool enabled = false;
    std::vector<std::filesystem::path> hidden;
    std::vector<std::filesystem::path> shown;  // the harness: its checkout and its build
};

struct SpawnOptions;
// Puts the child of `options` into the sandbox, `writable` its only writable folder (handed over
// to the sandbox's user); does nothing when the confinement is off.
void confine(SpawnOptions& options, const Confinement& confinement, const std::filesystem::path& writable);

}  // namespace grader
