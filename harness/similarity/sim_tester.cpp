#include "similarity/sim_tester.hpp"

#include "files/temporary_folder.hpp"
#include "files/text_files.hpp"
#include "process/process.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include <unistd.h>

namespace grader {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t sim_memory = std::size_t(2) << 30;
constexpr std::size_t sim_output_cap = std::size_t(512) << 20;  // its -o file: 300 texts' percentages take 10 MB

const char* program_name(SimLanguage language) { return language == SimLanguage::cpp ? "sim_c++" : "sim_c"; }

std::optional<fs::path> find_program(const std::string& name)
{
    char const* path = std::getenv("PATH");
    std::stringstream folders(path ? path : "/usr/bin:/bin");
    std::string folder;
    while (std::getline(folders, folder, ':'))
        if (!folder.empty() && ::access((fs::path(folder) / name).c_str(), X_OK) == 0)
            return fs::path(folder) / name;
    return std::nullopt;
}

std::string file_name(SimLanguage language, std::size_t i)
{
    return "f" + std::to_string(i) + (language == SimLanguage::cpp ? ".cpp" : ".c");
}

// index of "f12.cpp" (or -1)
int file_index(const std::string& name)
{
    if (name.size() < 2 || name[0] != 'f')
        return -1;
    return std::atoi(name.c_str() + 1);
}

// sim with `flags` on the texts, confined; its output file's text.
std::string run_sim(SimLanguage language, const std::vector<std::string>& flags, const std::vector<std::string>& texts,
                    const SimOptions& options)
{
    std::optional<fs::path> const program = find_program(program_name(language));
    if (!program)
        throw std::runtime_error(*sim_missing(language));
    TemporaryFolder const work("grader-similarity");
    make_grading_folder(work.path(), std::nullopt);
    SpawnOptions spawn;
    spawn.argv = {program->string()};
    spawn.argv.insert(spawn.argv.end(), flags.begin(), flags.end());
    spawn.argv.insert(spawn.argv.end(), {"-o", "sim.txt"});
    for (std::size_t i = 0; i < texts.size(); ++i) {
        write_text(work.path() / file_name(language, i), texts[i]);
        spawn.argv.push_back(file_name(language, i));
    }
    spawn.environment = minimal_environment();
    spawn.limits.memory_bytes = sim_memory;
    spawn.limits.cpu_seconds = options.wall_seconds;
    spawn.limits.file_bytes = sim_output_cap;
    View view;
    view.writable = work.path();
    view.starts_in_writable = true;
    view.runs_student_code = false;
    confine(spawn, Confinement{options.isolation, std::nullopt, {}, {}}, view);
    CommandResult const r = run_command(spawn, options.wall_seconds, 64 << 10);
    take_back(work.path());
    std::string const what = std::string(program_name(language)) + " on " + std::to_string(texts.size()) + " files";
    if (r.timed_out)
        throw std::runtime_error(what + " took more than " + std::to_string(int(options.wall_seconds)) + " s and was stopped");
    if (!r.succeeded())
        throw std::runtime_error(what + " " + r.status.describe() + (r.output.empty() ? "" : ": " + r.output.substr(0, 400)));
    return read_text(work.path() / "sim.txt");
}

// "File f3.cpp: 344 tokens, 56 lines": each text's tokens and lines
void read_sizes(const std::string& output, std::size_t count, std::vector<int>& tokens, std::vector<int>& lines)
{
    tokens.assign(count, 0);
    lines.assign(count, 0);
    std::istringstream in(output);
    for (std::string text; std::getline(in, text);) {
        char name[32] = {};
        int n = 0, l = 0;
        if (std::sscanf(text.c_str(), "File %31[^:]: %d tokens, %d line", name, &n, &l) == 3)
            if (int const i = file_index(name); i >= 0 && std::size_t(i) < count)
                tokens[i] = n, lines[i] = l;
    }
}

// The tokens of `runs` on their b side, each line counted once: sim finds, for each place of the text
// it scans, the longest match in the other, so the other's lines may be matched again and again by a
// passage the scanned text repeats (red team 21: a student repeating two idioms eight times made
// another's file 92 % "found" in theirs). A run's tokens count in the share of its lines not yet
// counted.
double tokens_on_side(std::vector<SimRun> runs, int line_count)
{
    auto const first = [](const SimRun& r) { return r.b_first; };
    auto const last = [](const SimRun& r) { return r.b_last; };
    std::sort(runs.begin(), runs.end(), [&](const SimRun& x, const SimRun& y) { return first(x) < first(y); });
    std::vector<bool> counted(std::size_t(std::max(line_count, 0)) + 2, false);
    double tokens = 0;
    for (SimRun const& r : runs) {
        int const from = std::max(first(r), 1), to = std::min(last(r), int(counted.size()) - 1);
        if (to < from)
            continue;
        int fresh = 0;
        for (int line = from; line <= to; ++line)
            if (!counted[line])
                counted[line] = true, ++fresh;
        tokens += double(r.tokens) * fresh / (to - from + 1);
    }
    return tokens;
}

// "f0.cpp: line 15-17           |f1.cpp: line 21-23       [33]" (sscanf: std::regex takes seconds
// on the 200 000 lines of 300 texts)
std::vector<SimRun> parse_runs(const std::string& output, std::size_t count)
{
    std::vector<SimRun> runs;
    std::istringstream in(output);
    for (std::string text; std::getline(in, text);) {
        char a[32] = {}, b[32] = {};
        SimRun run;
        if (std::sscanf(text.c_str(), "%31[^:]: line %d-%d |%31[^:]: line %d-%d [%d]", a, &run.a_first, &run.a_last, b,
                        &run.b_first, &run.b_last, &run.tokens) != 7)
            continue;
        run.a = file_index(a);
        run.b = file_index(b);
        if (run.a >= 0 && run.b >= 0 && run.a != run.b && std::size_t(std::max(run.a, run.b)) < count)
            runs.push_back(run);
    }
    return runs;
}

}  // namespace

SimLanguage sim_language_of(const std::string& file)
{
    return fs::path(file).extension() == ".glsl" ? SimLanguage::c : SimLanguage::cpp;
}

std::optional<std::string> sim_missing(SimLanguage language)
{
    if (find_program(program_name(language)))
        return std::nullopt;
    return std::string(program_name(language)) +
           " is not installed (Debian's similarity-tester: apt-get install similarity-tester)";
}

double SimPercentages::of(int i, int j) const
{
    auto const it = share.find({i, j});
    return it == share.end() ? 0 : it->second;
}

// Each pair on its own (-e), summarised (-n): a pair's runs are the same tokens on both sides, so the
// tokens they hold over each text's tokens are both shares (half the time of -a -p, which finds
// each pair twice).
SimPercentages sim_percentages(SimLanguage language, const std::vector<std::string>& texts, const SimOptions& options)
{
    std::string const output = run_sim(language, {"-e", "-n"}, texts, options);
    SimPercentages result;
    std::vector<int> lines;
    read_sizes(output, texts.size(), result.tokens, lines);
    for (SimRun const& run : parse_runs(output, texts.size()))
        result.runs[{std::min(run.a, run.b), std::max(run.a, run.b)}].push_back(run);
    for (auto const& [pair, runs] : result.runs) {
        // each side's runs (sim lists a pair's runs with the text it scanned first, as a)
        for (int const side : {pair.first, pair.second}) {
            std::vector<SimRun> as_a, as_b;
            for (SimRun const& run : runs)
                (run.a == side ? as_a : as_b).push_back(run);
            double scanned = 0;  // the scanned text's runs never overlap: their tokens add up
            for (SimRun const& run : as_a)
                scanned += run.tokens;
            double const tokens = std::max(scanned, tokens_on_side(as_b, lines[side]));
            int const other = side == pair.first ? pair.second : pair.first;
            if (result.tokens[side] > 0)
                result.share[{side, other}] = std::min(1.0, tokens / result.tokens[side]);
        }
    }
    return result;
}

const std::vector<SimRun>& SimPercentages::runs_of(int i, int j) const
{
    static std::vector<SimRun> const none;
    auto const it = runs.find({std::min(i, j), std::max(i, j)});
    return it == runs.end() ? none : it->second;
}

}  // namespace grader
