// The spread of the speed tests: each exercise's timed tests (grader.json's "speed") graded RUNS
// times for the reference's code and for each correct but slower variant in the exercise's
// calibration ("slow" in harness/exercises/NAME/tests/calibration.json, e.g. bresenham's every
// line drawn three times: a ratio between the rubric's bounds), on a quiet machine and beside two
// busy loops of a higher priority (nice -10, as root; else nice 0), with the ratio and the points
// of each run (a test whose blocks time several functions, as normals' does, gives their ratio
// together, the last of its output). Usage: speed_spread [RUNS] [EXERCISE...] (all of them when none
// is named)
#include "catalog/catalog.hpp"
#include "process/process.hpp"
#include "rubric/rubric.hpp"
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

// A copy of solutions/ with a slow variant's changes made to the exercise's file.
struct Variant {
    std::string what;
    fs::path folder;
};

std::vector<Variant> variants_of(const grader::ExerciseSpec& exercise, const fs::path& repository, const fs::path& work)
{
    std::vector<Variant> found = {{"the reference's code", repository / "solutions"}};
    std::ifstream in(repository / "harness/exercises" / exercise.name / "tests/calibration.json");
    if (!in)
        return found;
    for (nlohmann::json const& slow : nlohmann::json::parse(in).value("slow", nlohmann::json::array())) {
        fs::path const folder = work / slow.at("name").get<std::string>();
        fs::copy(repository / "solutions", folder, fs::copy_options::recursive);
        std::ifstream source(folder / exercise.source_file());
        std::stringstream text;
        text << source.rdbuf();
        std::string code = text.str();
        for (nlohmann::json const& change : slow.at("changes")) {
            std::string const find = change.at("find"), replace = change.at("replace");
            std::size_t const at = code.find(find);
            if (at == std::string::npos)
                throw std::runtime_error(exercise.name + "'s slow variant " + slow.at("name").get<std::string>() +
                                         ": not found in the solution: " + find);
            code.replace(at, find.size(), replace);
        }
        std::ofstream(folder / exercise.source_file()) << code;
        found.push_back({slow.value("what", slow.at("name").get<std::string>()), folder});
    }
    return found;
}

// "1.7 x6, 1.8 x4": each value and how many runs gave it
template <class Value>
std::string tally(const std::map<Value, int>& counts)
{
    std::string text;
    for (auto const& [value, runs] : counts)
        text += fmt::format("{}{} x{}", text.empty() ? "" : ", ", value, runs);
    return text;
}

double points_of(const grader::RubricExercise& rules, const std::string& test)
{
    for (grader::RubricTest const& t : rules.tests)
        if (t.name == test)
            return t.points;
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    int const runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
    std::vector<std::string> const only(argv + std::min(argc, 2), argv + argc);
    grader::Toolchain const toolchain = grader::load_toolchain(GRADER_BENCH_TOOLCHAIN);
    grader::Rubric const rubric = grader::load_rubric(toolchain.repository / "grader.json");
    fs::path const work = fs::temp_directory_path() / "grader-speed-spread";
    fs::remove_all(work);
    fs::create_directories(work);

    fmt::print("| | ratio min / median / max | points | blocks timed |\n|---|---|---|---|\n");
    for (grader::ExerciseSpec const& exercise : grader::catalog()) {
        grader::RubricExercise const* rules = rubric.find(exercise.name);
        std::vector<std::string> timed;
        for (grader::RubricTest const& t : rules ? rules->tests : std::vector<grader::RubricTest>{})
            if (t.timed)
                timed.push_back(t.name);
        if (timed.empty() || (!only.empty() && std::find(only.begin(), only.end(), exercise.name) == only.end()))
            continue;
        std::vector<Variant> const variants = variants_of(exercise, toolchain.repository, work);
        for (bool const busy : {false, true})
            for (Variant const& variant : variants)
                for (std::string const& test : timed) {
                    std::optional<BusyLoops> loops;
                    if (busy)
                        loops.emplace(2);
                    std::vector<double> ratios;
                    std::map<double, int> points;
                    std::map<int, int> blocks;  // 8 where the points were settled early (full or none), 21 otherwise
                    for (int k = 0; k < runs; ++k) {
                        fs::path const report = work / "report.json";
                        grader::SpawnOptions options;
                        options.argv = {GRADER_BENCH_GRADER, "grade", "--source", variant.folder.string(), "--exercise",
                                        exercise.name, "--out", "", "--json", report.string()};
                        options.environment = grader::minimal_environment({"TMPDIR"});
                        grader::run_command(options, 300, 1 << 20);
                        std::ifstream r(report);
                        nlohmann::json const j = nlohmann::json::parse(r);
                        for (auto const& t : j["exercises"][0]["tests"])
                            if (t["name"] == test) {
                                std::string const output = t["output"];
                                std::regex const ratio(R"(ratio ([0-9.]+))");
                                std::string last;  // the test's ratio: each function's come before it
                                for (auto m = std::sregex_iterator(output.begin(), output.end(), ratio);
                                     m != std::sregex_iterator(); ++m)
                                    last = (*m)[1];
                                if (!last.empty())
                                    ratios.push_back(std::stod(last));
                                std::smatch timed_blocks;
                                if (std::regex_search(output, timed_blocks, std::regex(R"(^([0-9]+) blocks of)")))
                                    ++blocks[std::stoi(timed_blocks[1])];
                                ++points[t["score"].get<double>()];
                            }
                    }
                    std::sort(ratios.begin(), ratios.end());
                    std::string const p = tally(points), b = tally(blocks);
                    if (ratios.empty())
                        ratios.push_back(0);
                    fmt::print("| {}.{}: {}, {} | {:.2f} / {:.2f} / {:.2f} | {} (of {:g}) | {} |\n", exercise.name, test,
                               variant.what, busy ? "two busy loops" : "quiet", ratios.front(), ratios[ratios.size() / 2],
                               ratios.back(), p, points_of(*rules, test), b);
                }
    }
    fs::remove_all(work);
    return 0;
}
