#include "build_test_program.hpp"

#include "batch/content_key.hpp"
#include "build/handed_in_file.hpp"
#include "files/text_files.hpp"
#include "files/whole_file.hpp"
#include "process/process.hpp"

#include <algorithm>
#include <cctype>
#include <csignal>
#include <fstream>
#include <sstream>

namespace grader {

namespace {

namespace fs = std::filesystem;

// The output without the compiler's temporary objects that the linker names ("/tmp/ccAbC123.o:"
// before "scanline.cpp:function f()"): a scan, not a std::regex, which recurses once a character
// and overflowed the stack on a student's line of 300 000.
std::string without_temporary_objects(const std::string& output)
{
    std::string kept;
    std::size_t from = 0;
    for (std::size_t at = output.find(".o:"); at != std::string::npos; at = output.find(".o:", at + 3)) {
        if (at < from + 8 || output.compare(at - 8, 2, "cc") != 0 ||
            !std::all_of(output.begin() + long(at) - 6, output.begin() + long(at), [](char c) { return std::isalnum((unsigned char)c); }))
            continue;
        std::size_t start = at - 8;  // with its folder, if it is one: the characters before that are not space
        if (start > from && output[start - 1] == '/')
            while (start > from && !std::isspace((unsigned char)output[start - 1]))
                --start;
        kept.append(output, from, start - from);
        from = at + 3;
    }
    return kept + output.substr(from);
}

constexpr double compile_wall_seconds = 60;
constexpr std::size_t compiler_memory = std::size_t(2) << 30;
constexpr std::size_t compiler_output_cap = 256 << 10;
constexpr std::size_t log_cap = 16 << 10;
constexpr std::size_t compiler_scratch = std::size_t(256) << 20;  // its temporary files
// each file the compiler writes (an object, the test program: under 1 MiB for every exercise), and
// so the disk a build takes: red team 10's `.fill 250000000` wrote 478 MB to the host's disk
constexpr std::size_t object_size_cap = std::size_t(32) << 20;

// The compiler (or the linker) in the build folder, the only one it may write: it sees the system,
// the harness's public files and that folder, so a student's #include reaches nothing else.
SpawnOptions compiler_command(const Toolchain& toolchain, std::vector<std::string> arguments, const fs::path& build,
                              const Confinement& confinement)
{
    SpawnOptions options;
    options.argv = {toolchain.compiler.string()};
    options.argv.insert(options.argv.end(), arguments.begin(), arguments.end());
    options.environment = minimal_environment();
    options.limits.memory_bytes = compiler_memory;
    options.limits.cpu_seconds = compile_wall_seconds;
    options.limits.file_bytes = object_size_cap;
    View view;
    view.writable = build;
    view.starts_in_writable = true;
    view.scratch_bytes = compiler_scratch;
    view.runs_student_code = false;
    confine(options, confinement, view);
    return options;
}

struct Step {
    bool ok;
    std::string output;
    double seconds;
    bool timed_out = false;
};

Step run_step(const SpawnOptions& options)
{
    CommandResult const r = run_command(options, compile_wall_seconds, compiler_output_cap);
    std::string output = r.output;
    if (r.timed_out)
        output += "\n(the compiler took more than " + std::to_string(int(compile_wall_seconds)) + " s and was stopped)";
    else if (r.status.signaled)
        output += "\n(the compiler was " + r.status.describe() + ")";
    if (output.find("File size limit exceeded") != std::string::npos || (r.status.signaled && r.status.code == SIGXFSZ))
        output += "\n(a file the compiler writes, an object or the test program, may not exceed " +
                  std::to_string(object_size_cap >> 20) + " MiB)";
    return {r.succeeded(), output, r.wall_seconds, r.timed_out};
}

// A file's name in the compiler's messages: its path in the submission (never a folder of the server's).
std::string as_handed_in(const fs::path& file, const fs::path& source_dir)
{
    return file.lexically_relative(source_dir).string();
}

// Compiles the copy in work_dir alone: whether it compiles, and what the compiler said (of `shown`).
Step compile_alone(const Toolchain& toolchain, const std::string& shown, const fs::path& copy, const fs::path& work_dir,
                   const Confinement& confinement)
{
    std::vector<std::string> arguments = toolchain.compile_flags;
    arguments.insert(arguments.end(), {"-c", copy.string(), "-o", (work_dir / (copy.stem().string() + ".o")).string()});
    Step step = run_step(compiler_command(toolchain, arguments, work_dir, confinement));
    take_back(work_dir, confinement.group);
    step.output = replace_all(step.output, copy.string(), shown);
    return step;
}

std::string contents(const fs::path& path)
{
    return read_whole_file(path).value_or("");
}

// The submission's copy of the exercise's header, when it differs from the harness's: it is not
// used, which explains a "not declared" error for a helper declared there.
std::optional<std::string> header_note(const Toolchain& toolchain, const ExerciseSpec& exercise, const fs::path& source_dir)
{
    std::string const name = exercise.name + ".hpp";
    fs::path const theirs = source_dir / name, ours = toolchain.repository / "exercises" / name;
    // theirs read as a handed-in file: regular, through no link, at most 1 MiB (red team 11: a
    // sparse header of 5 GB cost the grader 8 GB)
    HandedInFile const handed_in = read_handed_in_file(source_dir, name);
    if (!handed_in.problem.empty() || !fs::is_regular_file(ours) || handed_in.text == contents(ours))
        return std::nullopt;
    return theirs.string() + " differs from the harness's copy and is not used: the grader compiles against " +
           ours.string() + " (declare your helpers in " + exercise.source_file() + ")";
}

std::string cap(std::string text)
{
    if (text.size() > log_cap)
        text = text.substr(0, log_cap) + "\n... (output cut at " + std::to_string(log_cap >> 10) + " KiB)";
    return text;
}

// The build's end: its log (capped), the diagnostics read from it, and the failure, if any.
BuildResult& finished(BuildResult& result, const std::string& log, BuildResult::Failure failure = BuildResult::Failure::none,
                      std::string message = "")
{
    result.log = cap(log);
    result.diagnostics = parse_diagnostics(result.log);
    result.failure = failure;
    result.message = std::move(message);
    return result;
}

}  // namespace

BuildResult build_test_program(const Toolchain& toolchain, const ExerciseSpec& exercise, const fs::path& source_dir,
                               const fs::path& exercise_dir, const Confinement& confinement)
{
    BuildResult result;
    fs::path const work_dir = exercise_dir / "build";
    make_grading_folder(work_dir, confinement.group);
    fs::path const source = source_dir / exercise.source_file();
    if (!fs::exists(fs::symlink_status(source))) {
        result.failure = BuildResult::Failure::missing_file;
        result.message = exercise.source_file() + " not found";  // as the submission names it: no folder of the grader's
        return result;
    }
    if (auto note = header_note(toolchain, exercise, source_dir))
        result.notes.push_back(*note);

    // the student's file, and the exercises it builds on: the references', called in a process of
    // their own (probes/prerequisite_wire.hpp), or where there are none (a kit) the student's own
    std::vector<fs::path> libraries;
    std::vector<fs::path> sources = {source};
    for (std::string const& dependency : exercise.depends_on) {
        fs::path const& client = toolchain.exercises.at(dependency).prerequisite_client;
        if (!client.empty() && !toolchain.prerequisite_server.empty()) {
            libraries.push_back(client);
            result.prerequisite_server = toolchain.prerequisite_server;
            result.reference_dependencies.push_back(dependency);
        } else {
            sources.push_back(source_dir / (dependency + ".cpp"));
        }
    }
    // the copies the compiler reads: what was read once is what is compiled (handed_in_file.hpp)
    std::vector<fs::path> copies;
    for (fs::path const& file : sources) {
        if (!fs::exists(fs::symlink_status(file))) {
            result.failure = BuildResult::Failure::missing_file;
            result.message = file.filename().string() + " not found (" + exercise.name + " needs it)";
            return result;
        }
        HandedInFile const taken = read_handed_in_file(source_dir, file.lexically_relative(source_dir));
        if (!taken.problem.empty()) {
            result.failure = BuildResult::Failure::missing_file;
            result.message = taken.problem + (file == source ? "" : " (" + exercise.name + " needs it)");
            return result;
        }
        copies.push_back(work_dir / file.filename());
        write_text(copies.back(), taken.text);
    }

    // one run of the compiler compiles and links (each run in a sandbox costs a process or three):
    // the student's files first, then the test program, then the calls to the references
    result.executable = work_dir / ("test_" + exercise.name);
    std::vector<std::string> arguments = toolchain.compile_flags;
    for (fs::path const& copy : copies)
        arguments.push_back(copy.string());
    arguments.push_back(toolchain.exercises.at(exercise.name).probe_library.string());
    for (fs::path const& library : libraries)
        arguments.push_back(library.string());
    std::vector<std::string> const& system = toolchain.exercises.at(exercise.name).link_libraries;
    arguments.insert(arguments.end(), system.begin(), system.end());
    arguments.insert(arguments.end(), toolchain.link_flags.begin(), toolchain.link_flags.end());
    arguments.insert(arguments.end(), {"-o", result.executable.string()});
    Step build = run_step(compiler_command(toolchain, arguments, work_dir, confinement));
    take_back(work_dir, confinement.group);  // what the compiler wrote is the grader's now: nothing later may change it
    for (std::size_t i = 0; i < sources.size(); ++i)
        build.output = replace_all(build.output, copies[i].string(), as_handed_in(sources[i], source_dir));
    // the linker names the compiler's temporary objects ("/tmp/ccAbC123.o:scanline.cpp:function f()"): the source says it
    build.output = without_temporary_objects(build.output);
    result.compile_seconds = build.seconds;
    if (build.ok) {
        result.executable_key = files_key({result.executable});
        return finished(result, build.output);
    }

    // it failed. With one file, and no word from the linker, or stopped at its time: that file does
    // not compile (compiled again alone, a file that takes the compiler its whole time would cost
    // it twice: red team 11). Else each file compiled alone says which does not compile; if all
    // do, it does not link.
    bool const linker_spoke = build.output.find("collect2") != std::string::npos ||
                              build.output.find("ld returned") != std::string::npos ||
                              build.output.find("undefined reference") != std::string::npos;
    if ((sources.size() == 1 && !linker_spoke) || build.timed_out)
        return finished(result, build.output, BuildResult::Failure::compile_error,
                        sources[0].filename().string() + " does not compile");
    for (std::size_t i = 0; i < sources.size(); ++i) {
        Step const step = compile_alone(toolchain, as_handed_in(sources[i], source_dir), copies[i], work_dir, confinement);
        result.compile_seconds += step.seconds;
        if (!step.ok)
            return finished(result, step.output, BuildResult::Failure::compile_error,
                            sources[i].filename().string() + " does not compile");
    }
    return finished(result, build.output, BuildResult::Failure::link_error, exercise.source_file() + " does not link");
}

}  // namespace grader
