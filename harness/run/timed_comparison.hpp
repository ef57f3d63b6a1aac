// Stage 2 for a timed test: the student's test program and the reference's run side by side, each
// in a process of its own (the student's confined, and alone in it: it may start no other
// process or thread where the grader is root), and do the same blocks of work in turn, the order
// alternating from round to round. Both start, and do their warm-up blocks, on any CPU, the two at
// once (their start is most of a GL program's cost: its context, its shaders); then the grader
// takes its turn (graders side by side time one at a time), moves both to the one CPU they are
// timed on, warms each up once more there, and times the rounds. The grader draws each block's inputs (a fresh seed) when it
// sends the block, takes each block's CPU time from the kernel's accounting of the process,
// receives all of the block's outputs, and keeps a sample of the student's, chosen after the
// block, with the reference's outputs for the same inputs, for the judge to check
// (observation/timed_protocol.hpp). Nothing the student's code
// does in its own process moves the reference's time, and a busy machine moves neither: CPU
// time is what each process used, however long it waited for a CPU.
#pragma once

#include "process/file_lock.hpp"
#include "run/run_test_program.hpp"

#include <filesystem>
#include <functional>

namespace grader {

struct TimedProgram {
    std::filesystem::path executable;
    RunOptions options;
};

struct TimedSettings {
    int rounds = 21;                     // blocks of each program, in pairs
    std::uint32_t inputs_per_block = 256;    // bresenham: 256 lines, about 4 ms of the reference's CPU time
                                             // here; normals: 256 rows of 256 vertices (a mesh of 130050 triangles)
    int sample = 16;                     // of the student's outputs kept per block
    double hopeless_ratio = 20;          // stop early when the student's code is this many times slower
    // stop early after a block whose sampled outputs this finds wrong: speed counts only for right
    // answers, so the judge scores the blocks up to it as it would have scored them all (nothing)
    std::function<bool(const TimedBlock&)> wrong_answers;
    // stop early, after settle_after_rounds (once, there: a check at every round after it would
    // give code fast in most blocks alone more draws at a lucky run), when the blocks so far score
    // full marks or none with room to spare (a ratio far below the one bound or far above the
    // other): more blocks would not change the points, only cost time. A ratio near a bound, or
    // between them, is timed in all rounds.
    int settle_after_rounds = 8;
    std::function<bool(const std::vector<TimedBlock>&)> settled;
    // the turn at timing, held from the first timed warm-up to the end (grader batch: a file's
    // lock); none: the programs are timed as soon as they have started
    std::function<FileLock()> take_turn;
};

// The timed test's run: completed with its blocks, or why not.
TestRun run_timed_test(const TimedProgram& student, const TimedProgram& reference, const std::string& test,
                       const Limits& limits, const TimedSettings& settings, std::string& output);

}  // namespace grader
