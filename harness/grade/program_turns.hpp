// Which test programs may run at the same time. A dependent exercise's program (scanline, uv_grid)
// may call its prerequisites' references: an oracle of their answers (probes/prerequisite_wire.hpp).
// Running beside another test program, of the same submission or, in a batch, of another, it
// could hand those answers over through a channel that no confinement closes between processes
// running at once (a scheduling parameter another user may read, a counter of the host's: the
// red team relayed 45 points that way). So a dependent's program runs alone: it waits until no
// other test program runs, and none starts while it runs; the others run side by side, as
// before. Nothing outlives a program (run/sandbox.hpp), and no confined program can write where
// a later one reads, so what it learnt dies with it.
//
// Within one grader, a shared mutex; across the graders of a batch, a lock file as well (flock,
// shared or exclusive), the same for all of them, and a second one beside it (LOCK.intent) that
// a dependent holds while it waits, so that no new shared turn starts before its own: flock alone
// would let the others' programs, overlapping, keep it waiting. Unconfined (--sandbox off), no
// turns are taken.
#pragma once

#include "process/file_lock.hpp"

#include <chrono>
#include <filesystem>
#include <mutex>
#include <shared_mutex>
#include <variant>

namespace grader {

class ProgramTurns {
public:
    // `lock_file` empty: this grader's programs only (a submission graded alone). `waits_file`: where
    // the seconds spent waiting for turns are written, in all, after each wait (grader batch reads
    // them: a wait for another student's dependent is not this submission's time, red team 11)
    ProgramTurns(bool taken, std::filesystem::path lock_file, std::filesystem::path waits_file = {});

    // Held while the program runs: the lock of this grader, then the batch's.
    class Turn {
    public:
        Turn() = default;

    private:
        friend class ProgramTurns;
        std::variant<std::monostate, std::shared_lock<std::shared_mutex>, std::unique_lock<std::shared_mutex>> local_;
        FileLock batch_;
    };
    Turn alone();           // a dependent's program
    Turn beside_others();   // any other program that holds student code

    double seconds_waited() const;

private:
    std::filesystem::path intent_file() const;
    void waited_since(std::chrono::steady_clock::time_point start);
    bool taken_;
    std::filesystem::path lock_file_, waits_file_;
    std::shared_mutex local_;
    mutable std::mutex waits_mutex_;
    double seconds_waited_ = 0;
};

}  // namespace grader
