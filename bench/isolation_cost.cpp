// What the isolation costs a submission: `grader grade` of the solutions with each level of
// --sandbox (off, users, bubblewrap), the levels interleaved round after round so that the
// machine's noise falls on all of them alike. Prints the median wall-clock time of each level and
// its ratio to grading unconfined, in the same run. Usage: isolation_cost [ROUNDS] (default 5)
#include "process/process.hpp"
#include "run/sandbox.hpp"
#include "toolchain/toolchain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv)
{
    int const rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    grader::Toolchain const toolchain = grader::load_toolchain(GRADER_BENCH_TOOLCHAIN);
    std::vector<std::string> levels = {"off"};
    if (geteuid() == 0)
        levels.push_back("users");
    if (grader::bubblewrap_problem().empty())
        levels.push_back("bubblewrap");
    std::map<std::string, std::vector<double>> seconds;
    for (int round = 0; round < rounds; ++round)
        for (std::string const& level : levels) {
            grader::SpawnOptions options;
            options.argv = {GRADER_BENCH_GRADER, "grade", "--source", (toolchain.repository / "solutions").string(),
                            "--sandbox", level, "--out", "", "--json", ""};
            options.environment = grader::minimal_environment({"TMPDIR"});
            grader::CommandResult const r = grader::run_command(options, 600, 1 << 20);
            std::smatch total;
            bool const full = std::regex_search(r.output, total, std::regex("Total ([0-9.]+)/([0-9.]+)")) &&
                              total[1] == total[2];
            if (!r.succeeded() || !full) {
                fmt::print(stderr, "grading with --sandbox {} failed:\n{}\n", level, r.output);
                return 1;
            }
            seconds[level].push_back(r.wall_seconds);
        }
    double const unconfined = median(seconds["off"]);
    fmt::print("the solutions, {} rounds, levels interleaved (median wall-clock seconds):\n", rounds);
    for (std::string const& level : levels)
        fmt::print("  --sandbox {:<10} {:6.2f} s  {:.2f}x unconfined\n", level, median(seconds[level]),
                   median(seconds[level]) / unconfined);
    return 0;
}
