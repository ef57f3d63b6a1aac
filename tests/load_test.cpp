// Limits that a busy machine does not break: a test is judged on the CPU time its program used,
// and a speed test on the CPU time of each program's blocks, so the reference solutions keep full
// marks while two busy loops of a higher priority than the grader's hold both cores.
#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace grader::testing {
namespace {

// Busy loops, one per core, at a priority above the grader's (nice -10); gone with this.
struct BusyLoops {
    std::vector<pid_t> loops;
    explicit BusyLoops(int count)
    {
        for (int k = 0; k < count; ++k) {
            pid_t const pid = fork();
            if (pid == 0) {
                setpriority(PRIO_PROCESS, 0, -10);
                volatile unsigned long spin = 0;
                while (true)
                    spin = spin + 1;
            }
            loops.push_back(pid);
        }
    }
    ~BusyLoops()
    {
        for (pid_t pid : loops) {
            kill(pid, SIGKILL);
            waitpid(pid, nullptr, 0);
        }
    }
};

TEST(Load, TheSolutionsKeepFullMarksBesideTwoBusyLoopsOfHigherPriority)
{
    if (geteuid() != 0)
        GTEST_SKIP() << "a priority above the grader's needs root";
    BusyLoops const busy(2);
    GraderRun const run = grade(repository() / "solutions", {"barycentric", "bresenham", "phong"});
    ASSERT_FALSE(run.report.is_null()) << run.output;
    for (auto const& e : run.report["exercises"])
        for (auto const& t : e["tests"])
            EXPECT_EQ(t["status"], "passed") << e["name"] << "." << t["name"] << ": " << t["output"].get<std::string>();
    EXPECT_EQ(run.report["score"], run.report["max_score"]) << run.output;
}

}  // namespace
}  // namespace grader::testing
