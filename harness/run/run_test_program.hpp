// Stage 2 of the flow: the test program runs in a process of its own (confined, run/sandbox.hpp),
// with a limit per test on the CPU time it uses (read from the kernel, all its threads together,
// so that a busy machine does not make it time out), a wall-clock bound that is a generous
// multiple of it, a memory limit, a cap on what it prints and on the disk it fills. It reports
// values only; when it crashes or hangs, the test it was running gets that status and the
// program is started again for the tests after it, so one bad test costs only itself. A program
// stopped by the wall-clock bound while its CPU time was within the limit (the machine was busy)
// is run again, a few times at most, and the run says so.
#pragma once

#include "observation/observation_stream.hpp"
#include "rubric/rubric.hpp"
#include "run/sandbox.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace grader {

// One block of a timed test (run/timed_comparison.hpp): the same inputs for both programs.
struct TimedBlock {
    std::uint64_t seed = 0;
    std::uint32_t count = 0;
    double student_seconds = 0, reference_seconds = 0;  // CPU time of each program's block
    double student_idle_seconds = 0;  // CPU time the student's program used while the reference's ran
    std::map<std::uint32_t, std::string> sample;  // some of the student's outputs, by input, chosen after the block
    std::map<std::uint32_t, std::string> reference_sample;  // the reference's outputs for the same inputs
};

struct TestRun {
    enum class Outcome { completed, error, crashed, timeout };
    Outcome outcome = Outcome::crashed;
    std::string reason;  // why it did not complete, for the student
    TestObservations observations;
    double seconds = 0;       // the CPU time the test used, from its begin to its end
    double wall_seconds = 0;  // and the wall-clock time it took
    std::vector<TimedBlock> blocks;  // a timed test's
    // a timed test's block that the student's program did not finish (a timeout): its seed and
    // count, the CPU time it had used, and the reference's fastest block of the same kind (the
    // seed's lowest bit: run/timed_comparison.cpp)
    std::optional<TimedBlock> unfinished;
    bool settled_early = false;  // a timed test stopped before its rounds: full marks already, with room to spare
    bool reference_served = false;  // a timed test's reference forked from its server (RunOptions::server)
    static TestRun stopped(Outcome outcome, std::string reason)  // one that did not complete
    {
        TestRun run;
        run.outcome = outcome;
        run.reason = std::move(reason);
        return run;
    }
};

struct ProgramRun {
    std::map<std::string, TestRun> tests;
    std::string output;  // what the program printed, stdout and stderr, up to the cap
    bool output_truncated = false;
    int starts = 0;      // how many times the program was started
    int served_starts = 0;  // of them, forked by a server of its runs (RunOptions::server)
    std::size_t observation_bytes = 0;  // read from it, all starts together
    double seconds = 0;
    std::vector<std::string> notes;  // for the report: tests run again because the machine was busy
};

// What the program gets besides the test names, and where it runs.
struct RunOptions {
    std::vector<std::string> arguments;
    std::vector<std::string> environment;  // "NAME=value", added to the minimal environment
    Confinement confinement = {};
    View view = {};                        // what it sees: its build, its shaders; its scratch space
    std::string executable_key;            // the program's content key when built: checked before each start
    std::filesystem::path server;          // a server of the program's runs, the grader's own (SpawnOptions::server)
    std::filesystem::path prerequisite_server;  // the reference functions it calls, if any (a dependent exercise)
    std::string prerequisite_caller;            // that exercise: the server answers its cases only
    std::vector<std::string> prerequisite_arguments;  // the server's own (the seed), before the program's
    // Where not 0: the first test is one the others need (a GLSL exercise's compile_shaders). It may
    // use this much CPU time (if more than the limit per test), and when it does not complete (a
    // timeout, a crash), the tests after it are not run.
    double first_test_seconds = 0;
};

ProgramRun run_test_program(const std::filesystem::path& executable, const std::vector<std::string>& tests,
                            const Limits& limits, const RunOptions& options = {});

// The environment of a program that runs OpenGL: Mesa's shader cache off (on a hit it reports
// success without compiling, so warnings vanish), the variables that choose a driver,
// llvmpipe's shaders compiled without LLVM's optimisation passes (GALLIVM_PERF=nopt, unless the
// grader's own environment sets GALLIVM_PERF): llvmpipe compiles each program at its first draw,
// and that costs about 40 % less, where a 64x64 frame drawn after it costs a tenth of a
// millisecond more (README, "GLSL"); in vectors of 4 floats, not the 8 of AVX
// (LP_NATIVE_VECTOR_WIDTH=128: the same pixels and values, bit for bit, for the solutions and
// every committed reference image; phong's program 16 % less CPU time, env_mapping's 10 %,
// tangent_space's and uv_grid's 8 %: LLVM generates less code); and malloc's heap in transparent
// huge pages, its threads in one arena (one_heap_in_huge_pages: LLVM's compiles fault in half as
// many pages, a GL program costs about a tenth less CPU time, and 3 to 9 % less again with one
// arena).
std::vector<std::string> graphics_environment();
// The same with the GL program's libraries' writable pages faulted in at once as they load
// (LD_AUDIT=`loader_audit`, run/libraries_faulted_in.cpp; none: unchanged): libLLVM's relocations
// then fault no page, and eglInitialize costs about a tenth less.
std::vector<std::string> faulting_in_libraries(std::vector<std::string> environment,
                                               const std::filesystem::path& loader_audit);
// The same for a program whose frames are timed (a speed test, a chart's cost of a frame): the
// shaders optimised and as wide as the driver makes them by default, and malloc's pages and the
// libraries' as by default.
std::vector<std::string> timed_graphics_environment(std::vector<std::string> environment);
// A timed test's program's (its student's and its reference's): the timed environment, and what it
// draws (a GLSL exercise's frames) llvmpipe draws in the program's own thread, so that its CPU
// time, which the grader reads, is the whole of the GPU's work on the CPU both programs share
// (run/timed_comparison.hpp).
std::vector<std::string> drawn_in_its_own_thread(std::vector<std::string> environment);
// The name of the folder, in a class's build cache, of the references' compiled shaders: one for
// each graphics_environment() (Mesa keys its entries by the driver's build and GALLIVM_PERF
// alone: code made for another vector width would run).
std::string reference_shaders_folder();
// The same for the references' programs that run in `environment` (the timed ones': their shaders
// optimised, and as wide as the driver makes them).
std::string reference_shaders_folder(const std::vector<std::string>& environment);
// The same with Mesa's shader cache on, in `folder` (none: unchanged), for the reference's programs
// alone, the grader's own code: their shaders are the same for every submission, and a class's
// later references find them compiled. Never a student's program: it could read the reference's
// compiled shaders there, or leave its own for the reference to run.
std::vector<std::string> keeping_compiled_shaders(std::vector<std::string> environment,
                                                  const std::filesystem::path& folder);

// The bounds of one test's run, from the limit on its CPU time.
struct TimeBounds {
    double cpu_seconds;     // its CPU time (all threads) may not exceed this: timeout
    double own_seconds;     // nor its wall-clock time less the time it waited for a CPU (sleeping)
    double wall_seconds;    // beyond this the machine is too busy: it is run again
    static TimeBounds of(double time_s);
    // Which bound a program that has used `cpu` seconds of CPU, had `own` seconds of wall-clock
    // time to itself (less its waits for a CPU) out of `wall`, has passed, in that order.
    enum class Exceeded { none, cpu, own, wall };
    Exceeded exceeded(double cpu, double own, double wall) const;
};
inline constexpr int busy_reruns = 2;  // a test stopped by a busy machine is run again this many times
inline constexpr char const* machine_too_busy = "the machine was too busy";  // the reason's end, then
inline bool stopped_by_a_busy_machine(const TestRun& test)
{
    return test.outcome == TestRun::Outcome::timeout && test.reason.find(machine_too_busy) != std::string::npos;
}

// A program's start, ready to spawn: argv, the minimal environment and the limits.
struct SpawnOptions;
SpawnOptions test_program_spawn(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
                                const Limits& limits, const RunOptions& options, double cpu_seconds);

}  // namespace grader
