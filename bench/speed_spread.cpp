// The spread of the speed test: bresenham's `speed` graded RUNS times for the reference's code and
// for a correct one that draws every line three times (a ratio between the rubric's bounds), on a
// quiet machine and beside two busy loops of a higher priority (nice -10, as root; else nice 0),
// with the ratio and the points of each run. Usage: speed_spread [RUNS]
#include "process/process.hpp"
#include "toolchain/toolchain.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

// Busy loops, one per core, at a priority above ours; gone with this.
struct BusyLoops {
    std::vector<pid_t> loops;
    explicit BusyLoops(int count)
    {
        for (int k = 0; k < count; ++k)
            if (pid_t const pid = fork(); pid == 0) {
                setpriority(PRIO_PROCESS, 0, -10);
                volatile unsigned long spin = 0;
                while (true)
                    spin = spin + 1;
            } else {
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

}  // namespace

int main(int argc, char** argv)
{
    int const runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
    grader::Toolchain const toolchain = grader::load_toolchain(GRADER_BENCH_TOOLCHAIN);
    fs::path const slow = fs::temp_directory_path() / "grader-speed-spread";
    fs::remove_all(slow);
    fs::create_directories(slow);
    std::ifstream in(toolchain.repository / "solutions/bresenham.cpp");
    std::stringstream text;
    text << in.rdbuf();
    std::string source = text.str();
    source = std::regex_replace(source, std::regex(R"(    std::vector<glm::ivec2> pixels = walk_along_x\()"),
                                "    for (int twice = 0; twice < 2; ++twice)\n"
                                "        walk_along_x(a, b.x - a.x, std::abs(b.y - a.y), b.y >= a.y ? 1 : -1);\n"
                                "    std::vector<glm::ivec2> pixels = walk_along_x(");
    std::ofstream(slow / "bresenham.cpp") << source;

    fmt::print("| | ratio min / median / max | points (of 2) |\n|---|---|---|\n");
    for (bool const busy : {false, true})
        for (auto [name, folder] : {std::pair{"the reference's code", toolchain.repository / "solutions"},
                                    std::pair{"every line drawn three times", slow}}) {
            std::optional<BusyLoops> loops;
            if (busy)
                loops.emplace(2);
            std::vector<double> ratios;
            std::map<double, int> points;
            for (int k = 0; k < runs; ++k) {
                fs::path const report = slow / "report.json";
                grader::SpawnOptions options;
                options.argv = {GRADER_BENCH_GRADER, "grade", "--source", folder.string(), "--exercise", "bresenham", "--out", "",
                                "--json", report.string()};
                options.environment = grader::minimal_environment({"TMPDIR"});
                grader::run_command(options, 300, 1 << 20);
                std::ifstream r(report);
                nlohmann::json const j = nlohmann::json::parse(r);
                for (auto const& t : j["exercises"][0]["tests"])
                    if (t["name"] == "speed") {
                        std::smatch m;
                        std::string const output = t["output"];
                        if (std::regex_search(output, m, std::regex(R"(ratio ([0-9.]+))")))
                            ratios.push_back(std::stod(m[1]));
                        ++points[t["score"].get<double>()];
                    }
            }
            std::sort(ratios.begin(), ratios.end());
            std::string p;
            for (auto [score, count] : points)
                p += fmt::format("{}{:g} x{}", p.empty() ? "" : ", ", score, count);
            if (ratios.empty())
                ratios.push_back(0);
            fmt::print("| {}, {} | {:.2f} / {:.2f} / {:.2f} | {} |\n", name, busy ? "two busy loops" : "quiet",
                       ratios.front(), ratios[ratios.size() / 2], ratios.back(), p);
        }
    fs::remove_all(slow);
    return 0;
}
