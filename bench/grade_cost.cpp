// What grading costs beyond compiling the student's files, measured in one run, interleaved:
//   compile  the compiler alone on the C++ exercises' files (the catalog's), with the grader's
//            flags and as many at once as the grader builds (one per core)
//   grade    `grader grade` on the same files: build, run, judge, report
//   regrade  the student's loop: one file edited (the first C++ exercise's), `grader grade
//            --exercise` on it, against the compiler alone on that file
//   GLSL     the same loop for each GLSL exercise (shaders compiled by the driver, renders)
// Prints medians and the harness's share, 1 - compile / grade. Usage: grade_cost [ROUNDS]
#include "build/build_test_program.hpp"
#include "catalog/catalog.hpp"
#include "process/process.hpp"
#include "toolchain/toolchain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using grader::Clock;

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

grader::SpawnOptions command(std::vector<std::string> argv, const fs::path& cwd)
{
    grader::SpawnOptions options;
    options.argv = std::move(argv);
    options.working_directory = cwd;
    options.environment = grader::minimal_environment({"TMPDIR"});
    return options;
}

void check(const grader::CommandResult& r, const std::string& what)
{
    if (!r.succeeded())
        throw std::runtime_error(what + " failed:\n" + r.output);
}

// the compiler alone on these files, as many at once as there are cores
double compile_alone(const grader::Toolchain& toolchain, const fs::path& folder, const std::vector<std::string>& names)
{
    auto const start = Clock::now();
    std::vector<std::thread> jobs;
    std::size_t next = 0;
    std::mutex lock;
    unsigned const cores = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned k = 0; k < std::min<std::size_t>(cores, names.size()); ++k)
        jobs.emplace_back([&] {
            for (;;) {
                std::string name;
                {
                    std::lock_guard<std::mutex> guard(lock);
                    if (next == names.size())
                        return;
                    name = names[next++];
                }
                std::vector<std::string> argv = {toolchain.compiler.string()};
                std::ifstream source(folder / (name + ".cpp"));
                std::vector<std::string> const& flags = grader::first_compile_flags(
                    toolchain, std::string(std::istreambuf_iterator<char>(source), {}));
                argv.insert(argv.end(), flags.begin(), flags.end());
                argv.insert(argv.end(), {"-c", name + ".cpp", "-o", name + ".o"});
                grader::SpawnOptions compile = command(argv, folder);
                compile.environment = grader::compiler_environment(toolchain);  // as the grader compiles
                check(grader::run_command(compile, 120, 1 << 20), "compiling " + name);
            }
        });
    for (std::thread& j : jobs)
        j.join();
    return grader::seconds_since(start);
}

double grade(const fs::path& folder, const std::vector<std::string>& only)
{
    // as a student runs it: the report and its images written
    std::vector<std::string> argv = {GRADER_BENCH_GRADER, "grade", "--source", folder.string(), "--out", (folder / "report").string()};
    for (std::string const& e : only)
        argv.insert(argv.end(), {"--exercise", e});
    auto const start = Clock::now();
    check(grader::run_command(command(argv, folder), 300, 4 << 20), "grading");
    return grader::seconds_since(start);
}

}  // namespace

int main(int argc, char** argv)
{
    int const rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
    grader::Toolchain const toolchain = grader::load_toolchain(GRADER_BENCH_TOOLCHAIN);
    fs::path const folder = fs::temp_directory_path() / "grader-bench-submission";
    fs::remove_all(folder);
    fs::create_directories(folder);
    std::vector<std::string> cpp, glsl;  // the exercises of each language, in the catalog's order
    fs::create_directories(folder / "shaders");
    for (grader::ExerciseSpec const& e : grader::catalog()) {
        (e.language == grader::Language::cpp ? cpp : glsl).push_back(e.name);
        fs::copy_file(toolchain.repository / "solutions" / e.source_file(), folder / e.source_file());
    }
    std::string const edited = cpp.front();

    std::vector<double> compile, full, compile_one, regrade;
    std::map<std::string, std::vector<double>> shader_regrade;
    grade(folder, {});  // warm the caches once, every exercise
    for (int round = 0; round < rounds; ++round) {
        compile.push_back(compile_alone(toolchain, folder, cpp));
        full.push_back(grade(folder, cpp));
        std::ofstream(folder / (edited + ".cpp"), std::ios::app) << "// edited in round " << round << "\n";
        compile_one.push_back(compile_alone(toolchain, folder, {edited}));
        regrade.push_back(grade(folder, {edited}));
        for (std::string const& e : glsl) {
            std::ofstream(folder / grader::find_exercise(e)->source_file(), std::ios::app) << "// edited in round " << round << "\n";
            shader_regrade[e].push_back(grade(folder, {e}));
        }
    }
    fs::remove_all(folder);

    double const c = median(compile), g = median(full), c1 = median(compile_one), r = median(regrade);
    fmt::print("{} rounds, {} cores, medians:\n", rounds, std::thread::hardware_concurrency());
    fmt::print("  {} C++ files: compile alone {:.3f} s, grade {:.3f} s, harness share {:.0f} %\n", cpp.size(), c, g, 100 * (1 - c / g));
    fmt::print("  one file ({}): compile alone {:.3f} s, regrade {:.3f} s, harness share {:.0f} %\n", edited, c1, r,
               100 * (1 - c1 / r));
    for (std::string const& e : glsl)
        fmt::print("  {}: regrade {:.3f} s ({} tests)\n", e, median(shader_regrade[e]), grader::find_exercise(e)->tests.size());
    return 0;
}
