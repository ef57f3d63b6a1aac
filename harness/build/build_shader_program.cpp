#include "build_shader_program.hpp"

#include "run/run_test_program.hpp"

#include <fstream>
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

BuildResult build_shader_program(const Toolchain& toolchain, const ExerciseSpec& exercise, const fs::path& source_dir,
                                 const fs::path& work_dir, const Limits& limits)
{
    BuildResult result;
    fs::path const source = source_dir / exercise.source_file();
    if (!fs::is_regular_file(source)) {
        result.failure = BuildResult::Failure::missing_file;
        result.message = source.string() + " not found";
        return result;
    }
    fs::path const shaders = work_dir / "shaders";
    fs::create_directories(shaders);
    fs::copy_file(source, shaders / source.filename(), fs::copy_options::overwrite_existing);
    result.executable = toolchain.exercises.at(exercise.name).probe_library;
    result.run_arguments = {"--shaders=" + shaders.string()};

    RunOptions options{result.run_arguments, graphics_environment()};
    ProgramRun const run = run_test_program(result.executable, {"compile_shaders"}, limits, work_dir, options);
    result.compile_seconds = run.seconds;
    TestRun const& compile = run.tests.at("compile_shaders");
    if (compile.outcome != TestRun::Outcome::completed || !compile.observations.values.count(0)) {
        result.failure = BuildResult::Failure::harness_error;
        result.message = "the grader could not compile the shaders: " + compile.reason;
        result.log = run.output;
        return result;
    }
    json const& report = compile.observations.values.at(0);
    result.graphics = GraphicsContext{report.value("backend", ""), report.value("renderer", ""), report.value("version", "")};

    // the same message comes from every shader that includes the file: keep one
    std::vector<std::string> const student_lines = lines_of(source);
    std::set<std::string> seen;
    for (json const& m : report.value("messages", json::array())) {
        Diagnostic d{m.value("file", ""), m.value("line", 0), m.value("column", 0), m.value("severity", "error"),
                     m.value("message", "")};
        bool const theirs = d.file == source.filename().string();
        d.file = theirs ? source.string() : d.file.empty() ? "" : "shaders/" + d.file;
        std::string const key = d.file + ":" + std::to_string(d.line) + ":" + d.message;
        if (!seen.insert(key).second)
            continue;
        result.diagnostics.push_back(d);
        result.log += (d.file.empty() ? "" : d.file + ":" + std::to_string(d.line) + ":" + std::to_string(d.column) + ": ") +
                      d.severity + ": " + d.message + "\n";
        if (theirs && d.line >= 1 && d.line <= int(student_lines.size()))
            result.log += "    " + std::to_string(d.line) + " | " + student_lines[std::size_t(d.line - 1)] + "\n";
    }
    if (!report.value("compiled", false)) {
        result.failure = BuildResult::Failure::compile_error;
        result.message = exercise.source_file() + " does not compile";
        if (result.diagnostics.empty())
            result.log += report.value("log", "");
    }
    return result;
}

}  // namespace grader
