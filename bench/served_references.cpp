// What a reference's run under a seed costs forked from grader batch's server of its runs
// (batch/reference_servers.hpp) against started as a program of its own: the machine's CPU time
// (/proc/stat, every core, the kernel's work included: a fork's page tables are the server's, an
// exit's the kernel's), one run after the other, the two ways alternating, for each exercise
// that renders; and a timed test of each timed reference that has a server (parallax's), its
// reference spawned, then served.  build/bench/served_references [ROUNDS]
#include "batch/reference_servers.hpp"
#include "catalog/catalog.hpp"
#include "rubric/rubric.hpp"
#include "run/run_test_program.hpp"
#include "run/timed_comparison.hpp"
#include "toolchain/toolchain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace grader;

namespace {

// The machine's busy CPU time so far, in seconds (user, nice, system, irq, softirq, steal).
double machine_busy_seconds()
{
    std::ifstream stat("/proc/stat");
    std::string cpu;
    unsigned long long user, nice, system, idle, iowait, irq, softirq, steal;
    stat >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal;
    return double(user + nice + system + irq + softirq + steal) / double(sysconf(_SC_CLK_TCK));
}

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    return values.empty() ? 0 : values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv)
{
    int const rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
    Toolchain const toolchain = load_toolchain(GRADER_BENCH_TOOLCHAIN);
    Rubric const rubric = load_rubric(toolchain.repository / "grader.json");
    std::vector<std::string> names;
    for (RubricExercise const& e : rubric.exercises)
        names.push_back(e.name);
    ReferenceServers const servers(toolchain, names);
    fs::path const scratch = fs::temp_directory_path() / "served-references-bench";
    fmt::print("{} servers; {} rounds, each exercise's reference under a seed spawned, then served\n",
               servers.size(), rounds);
    fmt::print("{:<14} {:>12} {:>12} {:>8}\n", "exercise", "spawned ms", "served ms", "ratio");
    double spawned_total = 0, served_total = 0;
    for (RubricExercise const& exercise : rubric.exercises) {
        ExerciseSpec const* spec = find_exercise(exercise.name);
        ExerciseToolchain const& tools = toolchain.exercises.at(exercise.name);
        if (!spec || !has_a_reference_server(*spec) || tools.reference_program.empty())
            continue;
        std::vector<std::string> tests;
        for (RubricTest const& test : exercise.tests)
            if (!test.timed)
                tests.push_back(test.name);
        RunOptions options;
        options.arguments = {"--seed=424242"};
        if (!spec->shader_files.empty())
            options.arguments.push_back("--shaders=" + tools.reference_shaders.string());
        options.environment = faulting_in_libraries(graphics_environment(), toolchain.loader_audit);
        options.view.scratch = scratch;
        std::vector<double> seconds[2];
        for (int round = 0; round < rounds + 1; ++round)  // the first round warms the page cache
            for (int served = 0; served < 2; ++served) {
                options.server = served ? reference_server_socket(servers.folder(), exercise.name) : fs::path();
                double const before = machine_busy_seconds();
                ProgramRun const run = run_test_program(tools.reference_program, tests, exercise.limits, options);
                double const used = machine_busy_seconds() - before;
                if (run.served_starts != served)
                    fmt::print(stderr, "{}: {} run not {}\n", exercise.name, served ? "a served" : "a spawned",
                               served ? "served" : "spawned");
                if (round > 0)
                    seconds[served].push_back(used);
            }
        double const spawned = median(seconds[0]), served = median(seconds[1]);
        spawned_total += spawned;
        served_total += served;
        fmt::print("{:<14} {:>12.0f} {:>12.0f} {:>8.2f}\n", exercise.name, 1000 * spawned, 1000 * served,
                   spawned > 0 ? served / spawned : 0);
    }
    fmt::print("{:<14} {:>12.0f} {:>12.0f} {:>8.2f}\n", "all", 1000 * spawned_total, 1000 * served_total,
               spawned_total > 0 ? served_total / spawned_total : 0);

    // a timed test's whole cost, the reference against itself, its reference spawned then served
    // (the student's side a program of its own both ways, its shaders compiled each time)
    for (RubricExercise const& exercise : rubric.exercises) {
        ExerciseSpec const* spec = find_exercise(exercise.name);
        ExerciseToolchain const& tools = toolchain.exercises.at(exercise.name);
        auto const timed = std::find_if(exercise.tests.begin(), exercise.tests.end(), [](const RubricTest& t) { return t.timed; });
        if (!spec || !has_a_timed_reference_server(*spec, tools) || timed == exercise.tests.end())
            continue;
        TimedProgram side{tools.timed_reference_program, {}};
        side.options.arguments = {"--shaders=" + tools.reference_shaders.string()};
        side.options.environment = drawn_in_its_own_thread(graphics_environment());
        side.options.view.scratch = scratch;
        std::vector<double> seconds[2];
        for (int round = 0; round < rounds + 1; ++round)
            for (int served = 0; served < 2; ++served) {
                TimedProgram reference = side;
                reference.options.server = served ? timed_reference_server_socket(servers.folder(), exercise.name) : fs::path();
                TimedSettings settings;
                settings.rounds = 8;  // as the speed tests that settle early
                std::string output;
                double const before = machine_busy_seconds();
                TestRun const run = run_timed_test(side, reference, timed->name, exercise.limits, settings, output);
                double const used = machine_busy_seconds() - before;
                if (run.outcome != TestRun::Outcome::completed || run.reference_served != bool(served))
                    fmt::print(stderr, "{}: the timed test {} ({})\n", exercise.name, run.reason,
                               run.reference_served ? "served" : "spawned");
                if (round > 0)
                    seconds[served].push_back(used);
            }
        double const spawned = median(seconds[0]), served = median(seconds[1]);
        fmt::print("{:<14} {:>12.0f} {:>12.0f} {:>8.2f}  (a timed test of 8 rounds, the reference's side)\n",
                   exercise.name + " timed", 1000 * spawned, 1000 * served, spawned > 0 ? served / spawned : 0);
    }
    fs::remove_all(scratch);
    return 0;
}
