// What a child forbids itself just before it runs its program, with two means of the kernel's that
// need neither a privilege nor a namespace, and so hold in a container where bubblewrap cannot run:
//   Landlock  an allow-list of the file system: the child may read and run only what `readable`
//             names, write only in `writable`, use only the `devices`; of /proc it sees its own
//             folder and a few files of the system's; it may send no signal and reach no abstract
//             Unix socket outside itself;
//   seccomp   no socket (of any family: no network, no Unix socket), no System V or POSIX IPC,
//             no file lock, no inotify or fanotify, no key ring: no channel to another process
//             beside it (a relay of the references' answers from one test program to another),
//             no memory file (memory no limit counts), and for a test program no other process.
// Both are inherited by everything the program starts and cannot be undone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grader {

struct SelfRestriction {
    std::vector<std::string> readable;  // files and folders it may read and run
    std::vector<std::string> writable;  // folders it may also write in (make, remove, truncate)
    std::vector<std::string> devices;   // device files it may read, write and control
    bool may_start_processes = true;    // false: threads only (seccomp refuses fork, vfork, clone of a process)
};

// The Landlock ABI this kernel offers (0 where it has none, or a container's filter forbids it).
int landlock_version();
// What it offers, for the report: "Landlock ABI 7" or why there is none.
std::string describe_landlock();

// Ready for the child: the masks of this kernel's Landlock and the seccomp program, made before it starts.
struct PreparedRestriction {
    SelfRestriction what;
    std::uint64_t handled_files = 0;  // the file accesses this ABI knows (0: no Landlock)
    std::uint64_t scoped = 0;         // the scopes it knows (abstract Unix sockets, signals)
    std::vector<unsigned char> filter;  // the seccomp program (struct sock_filter[]), never empty
};
PreparedRestriction prepare(SelfRestriction what);  // throws std::runtime_error

// The seccomp program in a memory file of its own, read from its start (for bubblewrap's --seccomp),
// close-on-exec; -1 with errno when it cannot be made.
int filter_file(const PreparedRestriction& restriction);

// In the child before exec (system calls only: it shares the grader's memory): 0, or the errno of what failed.
int restrict_self(const PreparedRestriction& restriction) noexcept;

}  // namespace grader
