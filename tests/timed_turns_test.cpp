// Graders side by side take turns at the timed tests (grader batch's timed lock), and the turn is
// for the timed rounds alone: both programs of a timed test start and warm up before it, while
// another grader's rounds run, and are moved to the one CPU they are timed on once it is theirs
// (run/timed_comparison.hpp). Two timed tests of bresenham's reference against itself, at once.
#include "run/timed_comparison.hpp"
#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <thread>

#include <sched.h>
#include <unistd.h>

namespace grader {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::vector<int> allowed_cpus()
{
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    std::vector<int> cpus;
    if (sched_getaffinity(0, sizeof allowed, &allowed) == 0)
        for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
            if (CPU_ISSET(cpu, &allowed))
                cpus.push_back(cpu);
    return cpus;
}

// The CPUs each running child of this process may use ("1", "0-1"), from the kernel.
std::vector<std::string> childrens_cpus()
{
    std::vector<std::string> cpus;
    for (fs::directory_entry const& entry : fs::directory_iterator("/proc")) {
        std::ifstream status(entry.path() / "status");
        std::string line, allowed;
        int parent = -1;
        while (std::getline(status, line)) {
            if (line.rfind("PPid:", 0) == 0)
                parent = std::atoi(line.c_str() + 5);
            if (line.rfind("Cpus_allowed_list:", 0) == 0)
                allowed = line.substr(line.find_first_not_of(" \t", 18));
        }
        if (parent == getpid())
            cpus.push_back(allowed);
    }
    return cpus;
}

TEST(TimedTurns, BothProgramsStartBeforeTheTurnAndAreTimedOnOneCPUInIt)
{
    ExerciseToolchain const& tools = testing::toolchain().exercises.at("bresenham");
    ASSERT_FALSE(tools.timed_reference_program.empty());
    fs::path const folder = testing::fresh_folder("timed-turns");
    fs::path const lock = folder / "timed.lock";
    std::vector<int> const allowed = allowed_cpus();
    ASSERT_FALSE(allowed.empty());
    int const cpu = allowed.back();

    std::mutex m;
    std::condition_variable changed;
    int waiting_for_the_turn = 0;  // tests that have started their programs and wait for the turn
    bool second_arrived_while_first_held_it = false;
    std::size_t programs_when_both_were_ready = 0;
    std::vector<std::vector<std::string>> cpus_in_the_rounds(2);
    std::vector<std::pair<double, double>> held(2);  // when each took the turn, and timed its last block
    auto const start = std::chrono::steady_clock::now();
    auto since_start = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

    auto timed = [&](int which, TestRun& run) {
        TimedProgram program{tools.timed_reference_program, {}};
        program.options.view.scratch = folder / ("scratch" + std::to_string(which));
        fs::create_directories(program.options.view.scratch);
        TimedSettings settings;
        settings.rounds = 3;
        settings.take_turn = [&, which] {
            {
                std::unique_lock<std::mutex> hold(m);
                ++waiting_for_the_turn;
                changed.notify_all();
            }
            FileLock turn(lock);
            std::unique_lock<std::mutex> hold(m);
            held[which].first = since_start();
            // the first to hold it waits (at most a minute) for the other to be ready to be timed:
            // its programs started and warmed up while this one holds the turn
            if (changed.wait_for(hold, 60s, [&] { return waiting_for_the_turn == 2; }) && held[1 - which].first == 0) {
                second_arrived_while_first_held_it = true;
                programs_when_both_were_ready = childrens_cpus().size();
            }
            return turn;
        };
        settings.wrong_answers = [&, which](const TimedBlock&) {  // after each timed block, the turn held
            std::lock_guard<std::mutex> hold(m);
            if (cpus_in_the_rounds[which].empty())
                cpus_in_the_rounds[which] = childrens_cpus();
            held[which].second = since_start();
            return false;
        };
        Limits limits;
        std::string output;
        run = run_timed_test(program, program, "speed", limits, settings, output);
    };
    TestRun first, second;
    std::thread a(timed, 0, std::ref(first)), b(timed, 1, std::ref(second));
    a.join();
    b.join();

    ASSERT_EQ(first.outcome, TestRun::Outcome::completed) << first.reason;
    ASSERT_EQ(second.outcome, TestRun::Outcome::completed) << second.reason;
    EXPECT_EQ(first.blocks.size(), 3u);
    EXPECT_TRUE(second_arrived_while_first_held_it) << "the other test's programs had not started and warmed up "
                                                       "while the first held the turn";
    EXPECT_EQ(programs_when_both_were_ready, 4u) << "the programs of both tests run before either is timed";
    auto const [earlier, later] = held[0].first < held[1].first ? std::pair(held[0], held[1]) : std::pair(held[1], held[0]);
    EXPECT_LE(earlier.second, later.first) << "one timed a block while the other held the turn";
    for (int which : {0, 1}) {
        // in its rounds: its two programs on the one CPU; the other test's (when they are still
        // running: waiting for the turn) on any CPU
        std::vector<std::string> const& cpus = cpus_in_the_rounds[which];
        EXPECT_EQ(std::count(cpus.begin(), cpus.end(), std::to_string(cpu)), allowed.size() > 1 ? 2 : long(cpus.size()))
            << ::testing::PrintToString(cpus);
    }
}

}  // namespace
}  // namespace grader
