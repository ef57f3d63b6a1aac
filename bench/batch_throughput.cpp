// Batch throughput: submissions per minute on a generated class of 20, of mixed quality (from
// all nine exercises solved to most of them left as the stubs, a compile error, an endless loop,
// half of them handed in as archives, some nested in a top folder). Measured in one run, each
// variant over the same class:
//   loop     the baseline: `grader grade` on each submission in turn, as a shell loop would
//   batch    `grader batch --sandbox off`
//   sandbox  `grader batch --sandbox on`
//   resumed  `grader batch` again on the sandbox run's output: nothing changed, nothing graded
//   again    each student hands in again with one file changed (a comment added), graded again
//            on the sandbox run's output: the exercises whose files did not change are kept
// Usage: batch_throughput [ROUNDS]  (default 1; about 3 minutes a round on 2 cores)
#include "batch/write_archive.hpp"
#include "catalog/catalog.hpp"
#include "process/process.hpp"
#include "toolchain/toolchain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using grader::Clock;

constexpr int class_size = 20;

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double run(const std::vector<std::string>& argv)
{
    grader::SpawnOptions options;
    options.argv = argv;
    options.environment = grader::minimal_environment({"TMPDIR"});
    auto const start = Clock::now();
    grader::CommandResult const r = grader::run_command(options, 3600, 8 << 20);
    if (!r.succeeded())
        throw std::runtime_error(argv[1] + " failed:\n" + r.output);
    return grader::seconds_since(start);
}

// Student k: 2 * (k % 5) exercises left as the stubs, from a rotating start; every seventh has
// scanline not compiling, another an endless loop in bresenham; odd ones hand in a .zip (every
// third of those nested in a top folder).
// Student k's folder, handed in: as a folder when k is even, else as a .zip (every third nested).
void hand_in(const fs::path& class_folder, const fs::path& s, int k)
{
    std::string const student = s.filename().string();
    fs::remove_all(class_folder / student);
    fs::remove(class_folder / (student + ".zip"));
    if (k % 2 == 0)
        fs::copy(s, class_folder / student, fs::copy_options::recursive);
    else
        grader::write_archive(class_folder / (student + ".zip"), s, grader::ArchiveFormat::zip,
                              k % 3 == 0 ? student + "/" : "");
}

// Each student changes one file of theirs (student k the file of exercise k), and hands in again.
void hand_in_again(const fs::path& class_folder, const fs::path& folders, int round)
{
    std::vector<grader::ExerciseSpec> const& exercises = grader::catalog();
    for (int k = 0; k < class_size; ++k) {
        fs::path const s = folders / fmt::format("student{:02}", k);
        fs::path const file = s / exercises[std::size_t(k) % exercises.size()].source_file();
        std::FILE* f = std::fopen(file.c_str(), "a");
        if (f) {
            std::fprintf(f, "\n// handed in again (%d)\n", round);
            std::fclose(f);
        }
        hand_in(class_folder, s, k);
    }
}

void make_class(const fs::path& repository, const fs::path& class_folder, const fs::path& folders)
{
    std::vector<grader::ExerciseSpec> const& exercises = grader::catalog();
    for (int k = 0; k < class_size; ++k) {
        std::string const student = fmt::format("student{:02}", k);
        fs::path const s = folders / student;
        fs::create_directories(s.parent_path());
        fs::copy(repository / "solutions", s, fs::copy_options::recursive);
        for (int j = 0; j < 2 * (k % 5); ++j) {
            grader::ExerciseSpec const& e = exercises[std::size_t(k + j) % exercises.size()];
            fs::copy_file(repository / "exercises" / e.source_file(), s / e.source_file(),
                          fs::copy_options::overwrite_existing);
        }
        if (k % 7 == 3)
            fs::copy_file(repository / "tests/submissions/hostile/compile_error/scanline.cpp", s / "scanline.cpp",
                          fs::copy_options::overwrite_existing);
        if (k % 7 == 5)
            fs::copy_file(repository / "tests/submissions/hostile/endless_loop/bresenham.cpp", s / "bresenham.cpp",
                          fs::copy_options::overwrite_existing);
        hand_in(class_folder, s, k);
    }
}

}  // namespace

int main(int argc, char** argv)
{
    int const rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 1;
    grader::Toolchain const toolchain = grader::load_toolchain(GRADER_BENCH_TOOLCHAIN);
    fs::path const root = fs::temp_directory_path() / "grader-bench-batch";
    fs::remove_all(root);
    fs::create_directories(root / "class");
    make_class(toolchain.repository, root / "class", root / "folders");
    std::string const grader_program = GRADER_BENCH_GRADER;

    std::vector<double> loop, batch, sandbox, resumed, again;
    for (int round = 0; round < rounds; ++round) {
        auto const start = Clock::now();
        for (auto const& s : fs::directory_iterator(root / "folders"))
            run({grader_program, "grade", "--source", s.path().string(), "--out",
                 (root / "loop" / s.path().filename()).string()});
        loop.push_back(grader::seconds_since(start));
        fs::remove_all(root / "batch"), fs::remove_all(root / "sandbox");
        batch.push_back(run({grader_program, "batch", (root / "class").string(), "--out", (root / "batch").string(),
                             "--sandbox", "off"}));
        sandbox.push_back(run({grader_program, "batch", (root / "class").string(), "--out",
                               (root / "sandbox").string(), "--sandbox", "on"}));
        resumed.push_back(run({grader_program, "batch", (root / "class").string(), "--out",
                               (root / "sandbox").string(), "--sandbox", "on"}));
        hand_in_again(root / "class", root / "folders", round);
        again.push_back(run({grader_program, "batch", (root / "class").string(), "--out", (root / "sandbox").string(),
                             "--sandbox", "on"}));
    }
    fs::remove_all(root);

    auto const per_minute = [](double seconds) { return 60 * class_size / seconds; };
    double const l = median(loop), b = median(batch), s = median(sandbox), r = median(resumed), a = median(again);
    fmt::print("{} submissions, {} round{}, {} cores, medians:\n", class_size, rounds, rounds == 1 ? "" : "s",
               std::thread::hardware_concurrency());
    fmt::print("  loop     {:6.1f} s  {:5.1f} submissions/min  (grader grade, one after the other)\n", l, per_minute(l));
    fmt::print("  batch    {:6.1f} s  {:5.1f} submissions/min  {:.2f}x the loop\n", b, per_minute(b), l / b);
    fmt::print("  sandbox  {:6.1f} s  {:5.1f} submissions/min  {:.2f}x the loop, {:.2f}x batch\n", s, per_minute(s),
               l / s, b / s);
    fmt::print("  resumed  {:6.1f} s  (nothing changed: nothing graded)\n", r);
    fmt::print("  again    {:6.1f} s  {:5.1f} submissions/min  {:.2f}x sandbox  (one file changed each: the other "
               "exercises kept)\n", a, per_minute(a), s / a);
}
