// The class benchmark (issue 13, part 4): a generated class graded in the sandbox, without and
// with the build cache, then handed in again with one changed file each, and the compile-only
// floor of the same class, all in one run. Each student's exercise k is, by (student + 3k) % 10:
//   0-2  the stub, untouched (the same bytes for every such student)
//   3-5  the reference solution
//   6-7  a correct variant written differently (the exercise's tests/alternative/)
//   8-9  a classic mistake (one of its calibration's known_wrong mutants, in turn)
// and every file a student changed ends with a comment naming them, as each student's own work
// differs from the next one's: the cache shares the untouched stubs across the class, and within
// a submission the files that two test programs hold (scanline's speed test links bresenham.o).
//   no cache  `grader batch --sandbox on --no-cache`: every file compiled for every program
//   cache     `grader batch --sandbox on`, its cache empty at the start
//   again     each student changes one C++ file (a comment), graded again on the cache's output:
//             the other exercises kept (--reuse), the untouched files' builds the cache's
//   floor     the class's C++ files compiled alone with the grader's flags, two at a time, no sandbox
// Usage: class_benchmark [STUDENTS]  (default 100; about 15 minutes on 2 cores)
//        class_benchmark STUDENTS --class-only DIR  (the class written into DIR, nothing graded: to
//        profile or try `grader batch` on)
#include "build/build_test_program.hpp"
#include "catalog/catalog.hpp"
#include "process/process.hpp"
#include "toolchain/toolchain.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using grader::Clock;

std::string read(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void write(const fs::path& path, const std::string& text)
{
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

double run(const std::vector<std::string>& argv)
{
    grader::SpawnOptions options;
    options.argv = argv;
    options.environment = grader::minimal_environment({"TMPDIR"});
    auto const start = Clock::now();
    grader::CommandResult const r = grader::run_command(options, 7200, 8 << 20);
    if (!r.succeeded())
        throw std::runtime_error(argv[0] + " " + argv[1] + " failed:\n" + r.output);
    return grader::seconds_since(start);
}

// The calibration's known_wrong mutant `which` (in turn) of the exercise's solution, written into
// the student's folder (its file: the exercise's own, or the one the mutant names).
void make_mistake(const fs::path& repository, const grader::ExerciseSpec& e, int which, const fs::path& folder)
{
    nlohmann::json const calibration =
        nlohmann::json::parse(read(repository / "harness/exercises" / e.name / "tests/calibration.json"));
    nlohmann::json const& wrong = calibration.at("known_wrong");
    nlohmann::json const& mutant = wrong.at(std::size_t(which) % wrong.size());
    std::string const file = mutant.value("file", e.source_file());
    std::string text = read(repository / "solutions" / file);
    for (nlohmann::json const& change : mutant.at("changes")) {
        std::string const find = change.at("find"), replace = change.at("replace");
        std::size_t const at = text.find(find);
        if (at == std::string::npos)
            throw std::runtime_error(e.name + "'s calibration: \"" + find + "\" is not in its solution");
        text.replace(at, find.size(), replace);
    }
    write(folder / file, text);
}

void make_class(const fs::path& repository, const fs::path& class_folder, int students)
{
    std::vector<grader::ExerciseSpec> const& exercises = grader::catalog();
    fs::create_directories(class_folder);
    for (int s = 0; s < students; ++s) {
        std::string const name = fmt::format("student{:03}", s);
        fs::path const folder = class_folder / name;
        fs::copy(repository / "solutions", folder, fs::copy_options::recursive);
        for (std::size_t k = 0; k < exercises.size(); ++k) {
            grader::ExerciseSpec const& e = exercises[k];
            int const kind = int((std::size_t(s) + 3 * k) % 10);
            if (kind <= 2) {
                for (std::string const& file : e.submitted_files())
                    fs::copy_file(repository / "exercises" / file, folder / file, fs::copy_options::overwrite_existing);
                continue;
            }
            fs::path const alternative = repository / "harness/exercises" / e.name / "tests/alternative";
            if (kind >= 6 && kind <= 7)
                for (std::string const& file : e.submitted_files())
                    if (fs::exists(alternative / file))
                        fs::copy_file(alternative / file, folder / file, fs::copy_options::overwrite_existing);
            if (kind >= 8)
                make_mistake(repository, e, s / 10, folder);
            write(folder / e.source_file(), read(folder / e.source_file()) + "\n// " + name + "'s own\n");
        }
    }
}

// Each student changes the file of one C++ exercise (student s the s-th in turn).
void hand_in_again(const fs::path& class_folder, int students)
{
    std::vector<grader::ExerciseSpec> cpp;
    for (grader::ExerciseSpec const& e : grader::catalog())
        if (e.language == grader::Language::cpp)
            cpp.push_back(e);
    for (int s = 0; s < students; ++s) {
        fs::path const file = class_folder / fmt::format("student{:03}", s) / cpp[std::size_t(s) % cpp.size()].source_file();
        write(file, read(file) + "// handed in again\n");
    }
}

// Every C++ file of the class compiled alone with the grader's first flags and environment, two at a time.
double compile_floor(const grader::Toolchain& toolchain, const fs::path& class_folder, const fs::path& objects)
{
    std::vector<std::vector<std::string>> commands;
    for (auto const& student : fs::directory_iterator(class_folder))
        for (grader::ExerciseSpec const& e : grader::catalog())
            if (e.language == grader::Language::cpp) {
                std::vector<std::string> argv = {toolchain.compiler.string()};
                std::vector<std::string> const& flags =
                    grader::first_compile_flags(toolchain, read(student.path() / e.source_file()));
                argv.insert(argv.end(), flags.begin(), flags.end());
                fs::path const object = objects / (student.path().filename().string() + "-" + e.name + ".o");
                argv.insert(argv.end(), {"-c", (student.path() / e.source_file()).string(), "-o", object.string()});
                commands.push_back(argv);
            }
    fs::create_directories(objects);
    std::atomic<std::size_t> next{0};
    auto const start = Clock::now();
    auto worker = [&] {
        for (std::size_t k; (k = next++) < commands.size();) {
            grader::SpawnOptions options;
            options.argv = commands[k];
            options.environment = grader::compiler_environment(toolchain);  // as the grader compiles
            grader::run_command(options, 120, 1 << 20);  // a compile error costs its time too
        }
    };
    std::thread a(worker), b(worker);
    a.join(), b.join();
    return grader::seconds_since(start);
}

}  // namespace

int main(int argc, char** argv)
{
    int const students = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
    grader::Toolchain const toolchain = grader::load_toolchain(GRADER_BENCH_TOOLCHAIN);
    if (argc == 4 && std::string(argv[2]) == "--class-only") {
        make_class(toolchain.repository, argv[3], students);
        return 0;
    }
    fs::path const root = fs::temp_directory_path() / "grader-bench-class";
    fs::remove_all(root);
    make_class(toolchain.repository, root / "class", students);
    std::string const grader_program = GRADER_BENCH_GRADER;
    auto batch = [&](const std::string& out, std::vector<std::string> more) {
        std::vector<std::string> argv = {grader_program, "batch", (root / "class").string(), "--out",
                                         (root / out).string(), "--sandbox", "on", "--no-similarity"};
        argv.insert(argv.end(), more.begin(), more.end());
        return run(argv);
    };

    double const no_cache = batch("no-cache", {"--no-cache"});
    double const cache = batch("cache", {});
    hand_in_again(root / "class", students);
    double const again = batch("cache", {});
    double const floor = compile_floor(toolchain, root / "class", root / "objects");
    std::uintmax_t cache_bytes = 0;
    for (auto const& entry : fs::recursive_directory_iterator(root / "cache/.build-cache"))
        cache_bytes += entry.is_regular_file() ? entry.file_size() : 0;
    fs::remove_all(root);

    auto const per_minute = [&](double seconds) { return 60 * students / seconds; };
    fmt::print("{} submissions in the sandbox, {} cores:\n", students, std::thread::hardware_concurrency());
    fmt::print("  no cache  {:6.1f} s  {:5.1f} submissions/min  {:.2f}x the floor\n", no_cache, per_minute(no_cache),
               no_cache / floor);
    fmt::print("  cache     {:6.1f} s  {:5.1f} submissions/min  {:.2f}x the floor, {:.2f}x faster than no cache "
               "(the cache held {:.1f} MiB at the end)\n",
               cache, per_minute(cache), cache / floor, no_cache / cache, double(cache_bytes) / (1 << 20));
    fmt::print("  again     {:6.1f} s  {:5.1f} submissions/min  one C++ file changed each ({:.2f} s a student)\n", again,
               per_minute(again), again / students);
    fmt::print("  floor     {:6.1f} s  the class's C++ files compiled alone, two at a time\n", floor);
}
