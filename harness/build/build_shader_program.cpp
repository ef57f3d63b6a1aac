#include "build_shader_program.hpp"

#include "build/handed_in_file.hpp"
#include "files/text_files.hpp"

#include "run/run_test_program.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace grader {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& path)
{
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

}  // namespace

ShaderLines take_student_shaders(const ExerciseSpec& exercise, const fs::path& source_dir, const fs::path& exercise_dir,
                                 BuildResult& result, std::optional<unsigned> group)
{
    fs::path const shaders = exercise_dir / "shaders";
    fs::create_directories(shaders);
    ShaderLines lines;
    for (std::string const& file : exercise.shader_files) {
        HandedInFile const taken = read_handed_in_file(source_dir, fs::path("shaders") / file);
        if (!taken.problem.empty()) {
            result.failure = BuildResult::Failure::missing_file;
            result.message = taken.problem;
            return lines;
        }
        write_text(shaders / file, taken.text);
        lines[file] = lines_of(shaders / file);
    }
    take_back(shaders, group);
    result.run_arguments = {"--shaders=" + shaders.string()};
    return lines;
}

BuildResult prepare_shader_program(const Toolchain& toolchain, const ExerciseSpec& exercise, const fs::path& source_dir,
                                   const fs::path& exercise_dir, std::optional<unsigned> group, ShaderLines& lines)
{
    BuildResult result;
    result.executable = toolchain.exercises.at(exercise.name).probe_library;
    lines = take_student_shaders(exercise, source_dir, exercise_dir, result, group);
    return result;
}

BuildResult build_shader_program(const Toolchain& toolchain, const ExerciseSpec& exercise, const fs::path& source_dir,
                                 const fs::path& exercise_dir, const Limits& limits, const RunOptions& running)
{
    BuildResult result;
    result.executable = toolchain.exercises.at(exercise.name).probe_library;
    check_student_shaders(exercise, source_dir, exercise_dir, limits, result, running);
    return result;
}

void check_student_shaders(const ExerciseSpec& exercise, const fs::path& source_dir, const fs::path& exercise_dir,
                           const Limits& limits, BuildResult& result, const RunOptions& running)
{
    ShaderLines const lines = take_student_shaders(exercise, source_dir, exercise_dir, result, running.confinement.group);
    if (!result.ok())
        return;
    RunOptions options = running;
    options.arguments.insert(options.arguments.end(), result.run_arguments.begin(), result.run_arguments.end());
    options.first_test_seconds = shader_compile_seconds;
    ProgramRun const run = run_test_program(result.executable, {"compile_shaders"}, limits, options);
    judge_shader_check(exercise, lines, run.tests.at("compile_shaders"), run.output, result);
}

void judge_shader_check(const ExerciseSpec& exercise, const ShaderLines& lines, const TestRun& compile,
                        const std::string& output, BuildResult& result)
{
    result.compile_seconds += compile.wall_seconds;
    if (!compile.observations.begun && exercise.language == Language::cpp &&
        compile.outcome != TestRun::Outcome::completed) {
        // the student's C++ stopped the program before it reached the shaders: its tests will say why
        result.notes.push_back("the shaders were not checked: the test program stopped before (" + compile.reason + ")");
        return;
    }
    if (stopped_by_a_busy_machine(compile)) {  // its runs again too: the grader's trouble, not the student's
        result.failure = BuildResult::Failure::harness_error;
        result.message = "the machine was too busy to compile the shaders (grade again): " + compile.reason;
        result.log += output;
        return;
    }
    bool const driver_stuck = compile.observations.begun && (compile.outcome == TestRun::Outcome::timeout ||
                                                             compile.outcome == TestRun::Outcome::crashed);
    if (driver_stuck) {
        // the driver stuck on (or broke on) what it was given: a macro that grows, an array too large
        result.failure = BuildResult::Failure::compile_error;
        std::string files;
        for (std::string const& file : exercise.shader_files)
            files += (files.empty() ? "shaders/" : ", shaders/") + file;
        result.message = files + (compile.outcome == TestRun::Outcome::timeout ? ": the driver did not finish compiling them"
                                                                               : ": the driver failed compiling them");
        result.log += result.message + " (" + compile.reason + ")\n" + output;
        return;
    }
    if (compile.outcome != TestRun::Outcome::completed || !compile.observations.values.count(0)) {
        result.failure = BuildResult::Failure::harness_error;
        result.message = "the grader could not compile the shaders: " + compile.reason;
        result.log += output;
        return;
    }
    json const& report = compile.observations.values.at(0);
    result.graphics = GraphicsContext{report.value("backend", ""), report.value("renderer", ""), report.value("version", "")};

    // the same message comes from every shader that includes the file: keep one
    std::set<std::string> seen;
    for (json const& m : report.value("messages", json::array())) {
        Diagnostic d{m.value("file", ""), m.value("line", 0), m.value("column", 0), m.value("severity", "error"),
                     m.value("message", "")};
        auto const theirs = lines.find(d.file);
        d.file = d.file.empty() ? "" : "shaders/" + d.file;  // its path in the submission, as for C++ (no server folder)
        std::string const key = d.file + ":" + std::to_string(d.line) + ":" + d.message;
        if (!seen.insert(key).second)
            continue;
        result.diagnostics.push_back(d);
        result.log += (d.file.empty() ? "" : d.file + ":" + std::to_string(d.line) + ":" + std::to_string(d.column) + ": ") +
                      d.severity + ": " + d.message + "\n";
        if (theirs != lines.end() && d.line >= 1 && d.line <= int(theirs->second.size()))
            result.log += "    " + std::to_string(d.line) + " | " + theirs->second[std::size_t(d.line - 1)] + "\n";
    }
    if (!report.value("compiled", false)) {
        result.failure = BuildResult::Failure::compile_error;
        result.message = "the shaders do not compile";
        for (std::string const& file : exercise.shader_files)
            if (result.log.find(file) != std::string::npos)
                result.message = "shaders/" + file + " does not compile";
        if (result.diagnostics.empty())
            result.log += report.value("log", "");
    }
}

}  // namespace grader
