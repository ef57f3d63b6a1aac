// Stage 2 of the flow: the test program runs in its own process group, with a time limit per
// test (measured from outside), a CPU limit, a memory limit and a cap on what it prints. It
// reports values only; when it crashes or hangs, the test it was running gets that status and the
// program is started again for the tests after it, so one bad test costs only itself.
#pragma once

#include "observation/observation_stream.hpp"
#include "rubric/rubric.hpp"
#include "run/sandbox.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace grader {

struct TestRun {
    enum class Outcome { completed, error, crashed, timeout };
    Outcome outcome = Outcome::crashed;
    std::string reason;  // why it did not complete, for the student
    TestObservations observations;
    double seconds = 0;  // wall-clock, from the test's begin to its end, seen by the grader
};

struct ProgramRun {
    std::map<std::string, TestRun> tests;
    std::string output;  // what the program printed, stdout and stderr, up to the cap
    bool output_truncated = false;
    int starts = 0;      // how many times the program was started
    double seconds = 0;
};

// What the program gets besides the test names: arguments before them, environment variables.
struct RunOptions {
    std::vector<std::string> arguments;
    std::vector<std::string> environment;  // "NAME=value", added to the minimal environment
    Confinement confinement = {};          // the sandbox, when on (run/sandbox.hpp)
};

ProgramRun run_test_program(const std::filesystem::path& executable, const std::vector<std::string>& tests,
                            const Limits& limits, const std::filesystem::path& work_dir, const RunOptions& options = {});

// The environment of a program that runs OpenGL: Mesa's shader cache off (on a hit it reports
// success without compiling, so warnings vanish), and the variables that choose a driver.
std::vector<std::string> graphics_environment();

}  // namespace grader
