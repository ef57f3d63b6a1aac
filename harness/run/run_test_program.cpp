#include "run_test_program.hpp"

#include "process/process.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include <poll.h>
#include <unistd.h>

namespace grader {

namespace {

constexpr std::size_t observation_cap = std::size_t(64) << 20;
// After this many timeouts the remaining tests are not run: an endless loop usually hangs every
// test, and waiting for each would make the student's loop slow for no information.
constexpr int timeouts_before_giving_up = 2;
constexpr std::size_t file_size_cap = std::size_t(16) << 20;

std::string seconds_text(double seconds)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g s", seconds);
    return text;
}

// Why the program stopped in the middle of a test (or before the first one).
std::string crash_reason(const ExitStatus& status)
{
    if (!status.signaled)
        return "the test program exited (code " + std::to_string(status.code) +
               ") in the middle of this test: does your code call exit()?";
    switch (status.code) {
    case SIGSEGV: return "crashed: segmentation fault (an invalid memory access, or a stack overflow from deep recursion)";
    case SIGABRT: return "crashed: aborted (a failed assertion, std::terminate, or memory corruption)";
    case SIGFPE: return "crashed: arithmetic exception (an integer division by zero?)";
    case SIGBUS: return "crashed: bus error (an invalid memory access)";
    case SIGILL: return "crashed: illegal instruction";
    default: return "crashed: " + status.describe();
    }
}

struct Attempt {
    Clock::time_point started = Clock::now();
    ObservationReader reader;
    std::string current;                    // the test running when it stopped
    std::map<std::string, double> seconds;  // per ended test
    bool timed_out = false;
    std::string stop_reason;                // set when the grader stopped it (time, output)
    TestRun::Outcome stop_outcome = TestRun::Outcome::timeout;
    ExitStatus status;
};

// One start of the program on the given tests; reads until it ends or is stopped.
Attempt run_once(const std::filesystem::path& executable, const std::vector<std::string>& tests,
                 const Limits& limits, const std::filesystem::path& work_dir, const RunOptions& run_options, ProgramRun& run)
{
    SpawnOptions options;
    options.argv = {executable.string()};
    options.argv.insert(options.argv.end(), run_options.arguments.begin(), run_options.arguments.end());
    options.argv.insert(options.argv.end(), tests.begin(), tests.end());
    options.working_directory = work_dir;
    options.environment = minimal_environment();
    options.environment.push_back("HOME=" + work_dir.string());
    options.environment.push_back("GRADER_ACKNOWLEDGES_ON_FD4=1");  // timing marks wait for the grader
    options.environment.insert(options.environment.end(), run_options.environment.begin(), run_options.environment.end());
    options.limits.cpu_seconds = limits.time_s * double(tests.size() + 1);
    options.limits.memory_bytes = std::size_t(limits.memory_mb) << 20;
    options.limits.file_bytes = file_size_cap;
    options.observation_pipe = true;
    confine(options, run_options.confinement, work_dir);

    Attempt attempt;
    Child child = Child::spawn(options);
    ++run.starts;
    std::size_t const output_cap = std::size_t(limits.output_kb) << 10;
    auto test_start = Clock::now();
    int begun = 0;
    int acknowledged = 0;     // timing marks
    std::size_t printed = 0;  // by this start of the program
    bool output_open = true, observations_open = true;
    char buffer[65536];

    auto stop = [&](TestRun::Outcome outcome, std::string reason) {
        attempt.stop_outcome = outcome;
        attempt.stop_reason = std::move(reason);
        child.kill_group();
    };

    while (output_open || observations_open) {
        double const left = limits.time_s - seconds_since(test_start);
        if (left <= 0) {
            attempt.timed_out = true;
            stop(TestRun::Outcome::timeout, "timeout: still running after " + seconds_text(limits.time_s) + " (the time limit per test)");
            break;
        }
        pollfd fds[2] = {{output_open ? child.output_fd() : -1, POLLIN, 0},
                         {observations_open ? child.observation_fd() : -1, POLLIN, 0}};
        int const ready = poll(fds, 2, std::min(50, int(left * 1000) + 1));
        if (ready < 0 && errno != EINTR)
            break;
        if (ready <= 0) {
            // the program may have exited while something it started still holds the pipes
            if (child.try_wait() && ready == 0)
                break;
            continue;
        }
        // observations first: a test's begin is written before its code can print anything
        if (fds[1].revents) {
            ssize_t const n = read(child.observation_fd(), buffer, sizeof buffer);
            if (n <= 0) {
                observations_open = false;
            } else {
                std::string const before = attempt.reader.current_test();
                attempt.reader.feed(std::string_view(buffer, std::size_t(n)), seconds_since(attempt.started));
                for (; acknowledged < attempt.reader.timing_count(); ++acknowledged) {  // the program waits for these
                    char const byte = 1;
                    [[maybe_unused]] ssize_t const written = write(child.acknowledgement_fd(), &byte, 1);
                }
                if (attempt.reader.begun_count() != begun || attempt.reader.current_test() != before) {
                    if (!before.empty() && attempt.reader.tests().at(before).ended)
                        attempt.seconds[before] = seconds_since(test_start);
                    begun = attempt.reader.begun_count();
                    test_start = Clock::now();  // each test gets its own time
                }
                if (attempt.reader.bytes_read() > observation_cap) {
                    stop(TestRun::Outcome::error, "wrote more than 64 MiB of observations and was stopped");
                    break;
                }
            }
        }
        if (fds[0].revents) {
            ssize_t const n = read(child.output_fd(), buffer, sizeof buffer);
            if (n <= 0) {
                output_open = false;
            } else {
                printed += std::size_t(n);
                if (run.output.size() < output_cap)  // the report keeps the first output_kb of all starts
                    run.output.append(buffer, std::min(output_cap - run.output.size(), std::size_t(n)));
                if (printed > output_cap) {
                    run.output_truncated = true;
                    stop(TestRun::Outcome::error, "printed more than " + std::to_string(limits.output_kb) +
                                                      " KiB (the output limit) and was stopped");
                    break;
                }
            }
        }
    }
    attempt.current = attempt.reader.current_test();
    attempt.status = child.wait();
    attempt.reader.finish();
    return attempt;
}

}  // namespace

std::vector<std::string> graphics_environment()
{
    std::vector<std::string> environment = {"MESA_SHADER_CACHE_DISABLE=true"};
    for (char const* name : {"GRADER_GL_BACKEND", "LIBGL_ALWAYS_SOFTWARE", "GALLIUM_DRIVER", "LP_NUM_THREADS",
                             "MESA_LOADER_DRIVER_OVERRIDE", "__EGL_VENDOR_LIBRARY_FILENAMES", "__GLX_VENDOR_LIBRARY_NAME"})
        if (char const* value = std::getenv(name))
            environment.push_back(std::string(name) + "=" + value);
    return environment;
}

ProgramRun run_test_program(const std::filesystem::path& executable, const std::vector<std::string>& tests,
                            const Limits& limits, const std::filesystem::path& work_dir, const RunOptions& options)
{
    ProgramRun run;
    auto const start = Clock::now();
    std::vector<std::string> remaining = tests;
    int timeouts = 0;
    while (!remaining.empty()) {
        if (timeouts >= timeouts_before_giving_up) {
            for (std::string const& name : remaining)
                run.tests[name] = TestRun{TestRun::Outcome::timeout,
                                          "not run: " + std::to_string(timeouts) +
                                              " tests of this exercise timed out already (fix the endless loop first)",
                                          {}, 0};
            break;
        }
        Attempt attempt = run_once(executable, remaining, limits, work_dir, options, run);
        auto const& observed = attempt.reader.tests();

        // why it stopped, for the test it was running
        TestRun::Outcome outcome = TestRun::Outcome::crashed;
        std::string reason;
        if (!attempt.stop_reason.empty()) {
            outcome = attempt.stop_outcome;
            reason = attempt.stop_reason;
        } else if (attempt.status.signaled && attempt.status.code == SIGXCPU) {
            outcome = TestRun::Outcome::timeout;
            reason = "timeout: used up its CPU time";
        } else {
            reason = crash_reason(attempt.status);
        }

        std::vector<std::string> not_reached;
        bool stopped_in_a_test = false;
        for (std::string const& name : remaining) {
            auto const it = observed.find(name);
            TestRun test;
            if (it != observed.end())
                test.observations = it->second;
            if (it != observed.end() && it->second.ended) {
                test.seconds = attempt.seconds.count(name) ? attempt.seconds.at(name) : 0;
                bool const failed = !it->second.error.empty() || !it->second.protocol_problem.empty();
                test.outcome = failed ? TestRun::Outcome::error : TestRun::Outcome::completed;
                test.reason = !it->second.error.empty() ? it->second.error : it->second.protocol_problem;
            } else if (it != observed.end() && it->second.begun && name == attempt.current && !stopped_in_a_test) {
                test.outcome = outcome;
                test.reason = reason;
                stopped_in_a_test = true;
            } else {
                not_reached.push_back(name);
                continue;
            }
            run.tests[name] = test;
        }

        if (!not_reached.empty() && !stopped_in_a_test) {
            // it stopped before its first remaining test began: it cannot even load
            std::string const why = attempt.status.signaled || !attempt.stop_reason.empty()
                                        ? "before any test ran: " + reason
                                        : "the test program exited before running this test (code " +
                                              std::to_string(attempt.status.code) + ")";
            for (std::string const& name : not_reached)
                run.tests[name] = TestRun{outcome, why, {}, 0};
            break;
        }
        if (outcome == TestRun::Outcome::timeout)
            ++timeouts;
        remaining = not_reached;
    }
    run.seconds = seconds_since(start);
    return run;
}

}  // namespace grader
