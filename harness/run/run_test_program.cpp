#include "run_test_program.hpp"

#include "batch/content_key.hpp"
#include "process/process.hpp"
#include "run/disk_use.hpp"
#include "run/prerequisite_process.hpp"
#include "run/seconds_text.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include <poll.h>
#include <unistd.h>

namespace grader {

namespace {

// What the grader reads of an exercise's observations, all starts of its program together: the
// references' largest is 160 KiB; a program that writes more (to make the grader parse and keep
// it, start after start) is stopped.
constexpr std::size_t observation_cap = std::size_t(8) << 20;
// After this many timeouts the remaining tests are not run: an endless loop usually hangs every
// test, and waiting for each would make the student's loop slow for no information.
constexpr int timeouts_before_giving_up = 2;
constexpr std::size_t file_size_cap = std::size_t(16) << 20;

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
    ObservationReader reader;
    std::string current;                        // the test running when it stopped
    std::map<std::string, double> seconds;      // CPU, per ended test
    std::map<std::string, double> wall_seconds;
    std::string stop_reason;                    // set when the grader stopped it (time, output, disk)
    TestRun::Outcome stop_outcome = TestRun::Outcome::timeout;
    bool machine_busy = false;                  // stopped by the wall-clock bound, its CPU time within the limit
    ExitStatus status;
};

// One start of the program on the given tests; reads until it ends or is stopped.
Attempt run_once(const std::filesystem::path& executable, const std::vector<std::string>& tests,
                 const Limits& limits, const RunOptions& run_options, ProgramRun& run)
{
    std::vector<std::string> arguments = run_options.arguments;
    arguments.insert(arguments.end(), tests.begin(), tests.end());
    SpawnOptions options = test_program_spawn(executable, arguments, limits, run_options,
                                              limits.time_s * double(tests.size() + 1) + run_options.first_test_seconds + 1);
    if (!run_options.executable_key.empty() && files_key({executable}) != run_options.executable_key)
        throw std::runtime_error("the test program " + executable.string() + " changed after it was built");

    Attempt attempt;
    std::optional<PrerequisiteProcess> prerequisites;
    if (!run_options.prerequisite_server.empty()) {
        ProcessLimits server_limits = options.limits;
        server_limits.memory_bytes = std::size_t(limits.memory_mb) << 20;
        std::vector<std::string> server_arguments = {"--for=" + run_options.prerequisite_caller};
        server_arguments.insert(server_arguments.end(), run_options.prerequisite_arguments.begin(),
                                run_options.prerequisite_arguments.end());
        server_arguments.insert(server_arguments.end(), arguments.begin(), arguments.end());
        prerequisites.emplace(run_options.prerequisite_server, server_arguments, server_limits, options);
    }
    Child child = Child::spawn(options);
    if (prerequisites)
        prerequisites->test_program_started();
    ++run.starts;
    run.served_starts += child.served() ? 1 : 0;
    // the first test's, until a test after it begins (its loading counts as the first test's)
    bool const first_is_longer = run_options.first_test_seconds > limits.time_s;
    TimeBounds const first_bounds = TimeBounds::of(first_is_longer ? run_options.first_test_seconds : limits.time_s),
                     usual_bounds = TimeBounds::of(limits.time_s);
    std::size_t const output_cap = std::size_t(limits.output_kb) << 10;
    std::uintmax_t const disk_cap = std::uintmax_t(limits.scratch_mb) << 20;
    DiskUse disk(run_options.confinement.isolation == Isolation::bubblewrap ? std::nullopt : options.user,
                 run_options.view.scratch);
    auto test_start = Clock::now(), last_disk_check = test_start;
    double test_cpu_start = 0, test_waiting_start = 0, grader_waiting_start = this_thread_waiting_seconds();
    int begun = 0;
    std::size_t printed = 0;  // by this start of the program
    bool output_open = true, observations_open = true;
    char buffer[65536];

    auto stop = [&](TestRun::Outcome outcome, std::string reason) {
        attempt.stop_outcome = outcome;
        attempt.stop_reason = std::move(reason);
        child.kill_group();
    };

    // until it has exited, its pipes closed or not: a program that closes them and sleeps is still
    // held to its time (red team 10: close(1), close(2), close(3), pause() left the grader waiting)
    for (;;) {
        double const cpu = child.cpu_seconds() - test_cpu_start, wall = seconds_since(test_start);
        // the wall-clock time it had to itself: less its wait for a CPU, and the grader's (which reads its pipes)
        double const own = wall - (child.waiting_seconds() - test_waiting_start) -
                           (this_thread_waiting_seconds() - grader_waiting_start);
        TimeBounds const& bounds = begun <= 1 ? first_bounds : usual_bounds;
        TimeBounds::Exceeded const exceeded = bounds.exceeded(cpu, own, wall);
        if (exceeded == TimeBounds::Exceeded::cpu) {
            char const* const which = begun <= 1 && first_is_longer
                                          ? " of CPU time (the first test's limit, which includes compiling the shaders)"
                                          : " of CPU time (the time limit per test)";
            stop(TestRun::Outcome::timeout, "timeout: used more than " + seconds_text(bounds.cpu_seconds) + which +
                                                ": stopped at " + seconds_text(cpu) +
                                                " of CPU time, " + seconds_text(wall) + " after the test began; an endless loop?");
            break;
        }
        if (exceeded == TimeBounds::Exceeded::own) {
            stop(TestRun::Outcome::timeout, "timeout: still running after " + seconds_text(own) + ", having used " +
                                                seconds_text(cpu) + " of CPU time: is it sleeping or waiting for input?");
            break;
        }
        if (exceeded == TimeBounds::Exceeded::wall) {
            attempt.machine_busy = true;
            stop(TestRun::Outcome::timeout, "timeout: stopped after " + seconds_text(wall) + " of wall-clock time with " +
                                                seconds_text(cpu) + " of CPU time: " + machine_too_busy);
            break;
        }
        if (disk.watching() && seconds_since(last_disk_check) > DiskUse::check_every_seconds) {
            last_disk_check = Clock::now();
            if (disk.bytes(child.program_pid()) > disk_cap) {
                stop(TestRun::Outcome::error, "wrote more than " + std::to_string(limits.scratch_mb) +
                                                  " MiB to disk (the scratch limit) and was stopped");
                break;
            }
        }
        pollfd fds[2] = {{output_open ? child.output_fd() : -1, POLLIN, 0},
                         {observations_open ? child.observation_fd() : -1, POLLIN, 0}};
        bool const pipes_closed = !output_open && !observations_open;
        if (pipes_closed && child.try_wait())
            break;
        int const ready = poll(fds, 2, pipes_closed ? 2 : 50);  // closed: it is exiting, or held to its time
        if (ready < 0 && errno != EINTR)
            break;
        if (ready <= 0) {
            // the program may have exited while something it started still holds the pipes: then
            // what it wrote before it exited is read (it may have written all of it after this
            // poll, while a busy machine kept the grader from looking), and nothing more waited for
            if (ready == 0 && child.try_wait()) {
                pollfd left[2] = {fds[0], fds[1]};
                if (poll(left, 2, 0) <= 0)
                    break;
            }
            continue;
        }
        // observations first: a test's begin is written before its code can print anything
        if (fds[1].revents) {
            ssize_t const n = read(child.observation_fd(), buffer, sizeof buffer);
            if (n <= 0) {
                observations_open = false;
            } else {
                std::string const before = attempt.reader.current_test();
                attempt.reader.feed(std::string_view(buffer, std::size_t(n)));
                if (attempt.reader.begun_count() != begun || attempt.reader.current_test() != before) {
                    double const now_cpu = child.cpu_seconds();
                    if (!before.empty() && attempt.reader.tests().at(before).ended) {
                        attempt.seconds[before] = now_cpu - test_cpu_start;
                        attempt.wall_seconds[before] = seconds_since(test_start);
                    }
                    begun = attempt.reader.begun_count();
                    test_start = Clock::now();  // each test gets its own time
                    test_cpu_start = now_cpu;
                    test_waiting_start = child.waiting_seconds();
                    grader_waiting_start = this_thread_waiting_seconds();
                }
                run.observation_bytes += std::size_t(n);
                if (run.observation_bytes > observation_cap) {
                    stop(TestRun::Outcome::error, "wrote more than 8 MiB of observations and was stopped");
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

TimeBounds::Exceeded TimeBounds::exceeded(double cpu, double own, double wall) const
{
    if (cpu > cpu_seconds)
        return Exceeded::cpu;
    if (own > own_seconds)
        return Exceeded::own;
    if (wall > wall_seconds)
        return Exceeded::wall;
    return Exceeded::none;
}

TimeBounds TimeBounds::of(double time_s)
{
    // a process that waits for nothing uses its CPU as fast as the wall clock goes, less the time
    // it waits for a CPU on a busy machine; a wall-clock bound ten times the limit still ends a
    // program that the machine starves
    return {time_s, 2 * time_s + 1, 10 * time_s + 5};
}

SpawnOptions test_program_spawn(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
                                const Limits& limits, const RunOptions& run_options, double cpu_seconds)
{
    SpawnOptions options;
    options.argv = {executable.string()};
    options.argv.insert(options.argv.end(), arguments.begin(), arguments.end());
    options.environment = minimal_environment();
    options.environment.insert(options.environment.end(), run_options.environment.begin(), run_options.environment.end());
    options.limits.cpu_seconds = cpu_seconds;
    options.limits.memory_bytes = std::size_t(limits.memory_mb) << 20;
    options.limits.file_bytes = std::min(file_size_cap, std::size_t(limits.scratch_mb) << 20);
    options.observation_pipe = true;
    options.server = run_options.server;
    View view = run_options.view;
    view.scratch_bytes = std::size_t(limits.scratch_mb) << 20;
    confine(options, run_options.confinement, view);
    return options;
}

constexpr char const* quick_shader_compiles = "GALLIVM_PERF=nopt";
constexpr char const* narrow_shader_vectors = "LP_NATIVE_VECTOR_WIDTH=128";

std::vector<std::string> graphics_environment()
{
    std::vector<std::string> environment = {"MESA_SHADER_CACHE_DISABLE=true", one_heap_in_huge_pages};
    for (char const* name : {"GRADER_GL_BACKEND", "LIBGL_ALWAYS_SOFTWARE", "GALLIUM_DRIVER", "LP_NUM_THREADS", "GALLIVM_PERF",
                             "LP_NATIVE_VECTOR_WIDTH", "MESA_LOADER_DRIVER_OVERRIDE", "__EGL_VENDOR_LIBRARY_FILENAMES",
                             "__GLX_VENDOR_LIBRARY_NAME"})
        if (char const* value = std::getenv(name))
            environment.push_back(std::string(name) + "=" + value);
    if (!std::getenv("GALLIVM_PERF"))
        environment.push_back(quick_shader_compiles);
    if (!std::getenv("LP_NATIVE_VECTOR_WIDTH"))
        environment.push_back(narrow_shader_vectors);
    return environment;
}

std::vector<std::string> faulting_in_libraries(std::vector<std::string> environment,
                                               const std::filesystem::path& loader_audit)
{
    if (!loader_audit.empty())
        set_variable(environment, "LD_AUDIT", loader_audit.string());
    return environment;
}

std::vector<std::string> timed_graphics_environment(std::vector<std::string> environment)
{
    for (char const* untimed_only : {quick_shader_compiles, narrow_shader_vectors, one_heap_in_huge_pages})
        environment.erase(std::remove(environment.begin(), environment.end(), std::string(untimed_only)),
                          environment.end());
    return without_variables(std::move(environment), "LD_AUDIT=");
}

std::vector<std::string> drawn_in_its_own_thread(std::vector<std::string> environment)
{
    environment = timed_graphics_environment(std::move(environment));  // its shaders as optimised as the driver does
    set_variable(environment, "LP_NUM_THREADS", "0");
    return environment;
}

std::string reference_shaders_folder(const std::vector<std::string>& environment)
{
    std::string text;
    for (std::string const& variable : environment)
        text += variable + "\n";
    return "reference-shaders-" + text_key(text);
}

std::string reference_shaders_folder() { return reference_shaders_folder(graphics_environment()); }

std::vector<std::string> keeping_compiled_shaders(std::vector<std::string> environment,
                                                  const std::filesystem::path& folder)
{
    if (folder.empty())
        return environment;
    environment = without_variables(std::move(environment), "MESA_SHADER_CACHE_");
    environment.insert(environment.end(), {"MESA_SHADER_CACHE_DISABLE=false", "MESA_SHADER_CACHE_DIR=" + folder.string(),
                                           "MESA_SHADER_CACHE_MAX_SIZE=64M"});
    return environment;
}

ProgramRun run_test_program(const std::filesystem::path& executable, const std::vector<std::string>& tests,
                            const Limits& limits, const RunOptions& options)
{
    ProgramRun run;
    auto const start = Clock::now();
    std::vector<std::string> remaining = tests;
    int timeouts = 0, reruns = 0;
    while (!remaining.empty()) {
        if (timeouts >= timeouts_before_giving_up) {
            for (std::string const& name : remaining)
                run.tests[name] = TestRun::stopped(TestRun::Outcome::timeout,
                                                   "not run: " + std::to_string(timeouts) +
                                                       " tests of this exercise timed out already (fix the endless loop first)");
            break;
        }
        bool const first_test_left = remaining.front() == tests.front();
        RunOptions this_start = options;  // the first test's time is its own, not that of those after it
        if (!first_test_left)
            this_start.first_test_seconds = 0;
        Attempt attempt = run_once(executable, remaining, limits, this_start, run);
        auto const& observed = attempt.reader.tests();

        // why it stopped, for the test it was running
        TestRun::Outcome outcome = TestRun::Outcome::crashed;
        std::string reason;
        if (!attempt.stop_reason.empty()) {
            outcome = attempt.stop_outcome;
            reason = attempt.stop_reason;
        } else if (attempt.status.signaled && attempt.status.code == SIGXCPU) {
            outcome = TestRun::Outcome::timeout;
            reason = "timeout: the kernel stopped it for its CPU time (more than the " + seconds_text(limits.time_s) +
                     " a test may use)";
        } else {
            reason = crash_reason(attempt.status);
        }
        auto const ended = [&](const std::string& name, const TestObservations& observations) {
            bool const failed = !observations.error.empty() || !observations.protocol_problem.empty();
            return TestRun{.outcome = failed ? TestRun::Outcome::error : TestRun::Outcome::completed,
                           .reason = !observations.error.empty() ? observations.error : observations.protocol_problem,
                           .observations = observations,
                           .seconds = attempt.seconds[name],
                           .wall_seconds = attempt.wall_seconds[name]};
        };
        if (attempt.machine_busy && reruns < busy_reruns) {
            // not the program's fault: the test it was running, and those after it, are run again
            ++reruns;
            std::vector<std::string> again;
            for (std::string const& name : remaining) {
                auto const it = observed.find(name);
                if (it != observed.end() && it->second.ended)
                    run.tests[name] = ended(name, it->second);
                else
                    again.push_back(name);
            }
            run.notes.push_back("run again: the machine was busy (" +
                                (attempt.current.empty() ? std::string("loading") : attempt.current) + " " +
                                reason.substr(reason.find(':') + 2) + ")");
            remaining = again;
            continue;
        }

        std::vector<std::string> not_reached;
        bool stopped_in_a_test = false;
        for (std::string const& name : remaining) {
            auto const it = observed.find(name);
            TestRun test;
            if (it != observed.end())
                test.observations = it->second;
            if (it != observed.end() && it->second.ended) {
                test = ended(name, it->second);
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
                run.tests[name] = TestRun::stopped(outcome, why);
            break;
        }
        auto const first = run.tests.find(tests.front());
        if (!not_reached.empty() && first_test_left && options.first_test_seconds > 0 && first != run.tests.end() &&
            first->second.outcome != TestRun::Outcome::completed) {
            // the first test did not complete: the others, which need it, are not run
            for (std::string const& name : not_reached)
                run.tests[name] = TestRun::stopped(outcome, "not run: " + tests.front() + " did not complete (" + reason + ")");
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
