#include "grader_fixture.hpp"

#include "catalog/catalog.hpp"
#include "process/process.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace grader::testing {

fs::path repository() { return GRADER_TEST_REPOSITORY; }
fs::path grader_path() { return GRADER_TEST_GRADER; }

ScriptRun run_script(const std::vector<std::string>& argv, const std::vector<std::string>& environment, double seconds,
                     const fs::path& folder)
{
    SpawnOptions options;
    options.argv = argv;
    options.working_directory = folder;
    options.environment = minimal_environment({"TMPDIR"});
    options.environment.insert(options.environment.end(), environment.begin(), environment.end());
    CommandResult const run = run_command(options, seconds, 4 << 20);
    return {run.succeeded(), run.output};
}

fs::path fresh_folder(const std::string& tag)
{
    static std::atomic<int> counter{0};
    fs::path const folder = fs::temp_directory_path() /
                            ("grader-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + "-" + tag);
    fs::remove_all(folder);
    fs::create_directories(folder);
    // the tests' copies of the solutions are as secret as the solutions: a grader confined by
    // users of its own (--sandbox users) cannot hide what the machine leaves readable to all
    fs::permissions(folder, fs::perms::owner_all, fs::perm_options::replace);
    return folder;
}

GraderRun run_grader(const std::vector<std::string>& arguments, const std::vector<std::string>& environment)
{
    bool const grading = !arguments.empty() && arguments[0] == "grade";
    fs::path const report = fresh_folder("report") / "report.json";
    SpawnOptions options;
    options.argv = {grader_path().string()};
    options.argv.insert(options.argv.end(), arguments.begin(), arguments.end());
    if (grading)
        options.argv.insert(options.argv.end(), {"--json", report.string()});
    options.environment = minimal_environment({"TMPDIR"});
    options.environment.insert(options.environment.end(), environment.begin(), environment.end());
    CommandResult const result = run_command(options, 300, 4 << 20);

    GraderRun run;
    run.exit_code = result.status.signaled ? 128 + result.status.code : result.status.code;
    run.output = result.output;
    run.seconds = result.wall_seconds;
    if (fs::exists(report))
        run.report = nlohmann::json::parse(read_file(report));
    fs::remove_all(report.parent_path());
    return run;
}

GraderRun grade(const fs::path& source, const std::vector<std::string>& exercises, const std::vector<std::string>& options)
{
    std::vector<std::string> arguments = {"grade", "--source", source.string()};
    for (std::string const& e : exercises)
        arguments.insert(arguments.end(), {"--exercise", e});
    arguments.insert(arguments.end(), options.begin(), options.end());
    GraderRun run = run_grader(arguments);
    if (run.exit_code != 0 || run.report.is_null())
        ADD_FAILURE() << "grader failed (exit " << run.exit_code << "):\n" << run.output;
    return run;
}

fs::path copy_of_solutions()
{
    fs::path const folder = fresh_folder("submission");
    fs::copy(repository() / "solutions", folder, fs::copy_options::recursive);
    return folder;
}

std::vector<fs::path> exercise_test_folders()
{
    std::vector<fs::path> folders;
    for (ExerciseSpec const& exercise : catalog())
        if (fs::path const folder = repository() / "harness/exercises" / exercise.name / "tests"; fs::is_directory(folder))
            folders.push_back(folder);
    return folders;
}

fs::path alternatives()
{
    struct Made {
        fs::path folder = fresh_folder("alternatives");
        Made()
        {
            for (fs::path const& tests : exercise_test_folders())
                if (fs::is_directory(tests / "alternative"))
                    fs::copy(tests / "alternative", folder, fs::copy_options::recursive);
        }
        ~Made() { fs::remove_all(folder); }
    };
    static Made const made;
    return made.folder;
}

fs::path calibration_variant(const std::string& exercise, const std::string& list, const std::string& name)
{
    nlohmann::json const calibration =
        nlohmann::json::parse(read_file(repository() / "harness" / "exercises" / exercise / "tests" / "calibration.json"));
    std::vector<Replacement> changes;
    for (nlohmann::json const& entry : calibration.at(list))
        if (entry.at("name") == name)
            for (nlohmann::json const& change : entry.at("changes"))
                changes.push_back({change.at("find"), change.at("replace")});
    if (changes.empty())
        throw std::invalid_argument(name + " is not in " + exercise + "'s calibration." + list);
    ExerciseSpec const* spec = find_exercise(exercise);
    if (!spec)
        throw std::invalid_argument(exercise + " is no exercise");
    fs::path const source = copy_of_solutions();
    fs::path const file = source / spec->source_file();  // NAME.cpp, or shaders/NAME.glsl
    write_file(file, mutate(read_file(file), changes));
    return source;
}

fs::path rubric_of_one_test(const std::string& exercise, const std::string& test)
{
    nlohmann::json rubric = nlohmann::json::parse(read_file(repository() / "grader.json"));
    nlohmann::json body = rubric["exercises"][exercise];
    body["tests"] = {{test, body["tests"][test]}};
    rubric["exercises"] = {{exercise, body}};
    fs::path const file = fresh_folder(exercise + "-" + test) / "grader.json";
    write_file(file, rubric.dump(2));
    return file;
}

nlohmann::json graded_alone(const fs::path& source, const std::string& exercise, const std::string& test,
                            const fs::path& rubric)
{
    GraderRun const run = grade(source, {exercise}, {"--rubric", rubric.string()});
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return test_of(run.report, exercise, test);
}

fs::path started_stubs()
{
    fs::path const started = fresh_folder("started");
    fs::copy(repository() / "exercises", started, fs::copy_options::recursive);
    for (ExerciseSpec const& spec : catalog())
        for (std::string const& file : spec.submitted_files())
            write_file(started / file, read_file(started / file) + "\n// started\n");
    return started;
}

TimedRounds timed_rounds(const std::string& output)
{
    if (output.rfind("21 blocks of ", 0) == 0)
        return TimedRounds::all;
    bool const stopped = output.rfind("8 blocks of ", 0) == 0 && output.find("(timing stopped after 8 blocks: ") != std::string::npos;
    if (stopped && output.find(" is full marks that more blocks would not change)") != std::string::npos)
        return TimedRounds::settled;
    if (stopped && output.find(" times the reference's is no marks, which more blocks would not change)") != std::string::npos)
        return TimedRounds::settled_without_marks;
    return TimedRounds::other;
}

std::string mutate(const std::string& source, const std::vector<Replacement>& replacements)
{
    std::string text = source;
    for (Replacement const& r : replacements) {
        std::size_t const at = text.find(r.find);
        if (at == std::string::npos || text.find(r.find, at + 1) != std::string::npos)
            throw std::invalid_argument("the mutation's text must occur exactly once: " + r.find);
        text.replace(at, r.find.size(), r.replace);
    }
    return text;
}

nlohmann::json grade_mutant(const std::string& exercise, const std::vector<Replacement>& replacements,
                            const std::string& relative, const std::vector<std::string>& options)
{
    fs::path const submission = copy_of_solutions();
    fs::path const file = submission / (relative.empty() ? find_exercise(exercise)->source_file() : relative);
    write_file(file, mutate(read_file(file), replacements));
    nlohmann::json report = grade(submission, {exercise}, options).report;
    fs::remove_all(submission);
    return report;
}

Toolchain const& toolchain()
{
    static Toolchain const t = load_toolchain(GRADER_TEST_TOOLCHAIN);
    return t;
}

std::string read_file(const fs::path& path)
{
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error("cannot read " + path.string());
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::size_t count_of(const std::string& text, const std::string& part)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size()))
        ++n;
    return n;
}

void write_file(const fs::path& path, const std::string& text)
{
    std::ofstream out(path);
    out << text;
}

const nlohmann::json& exercise_of(const nlohmann::json& report, const std::string& name)
{
    for (auto const& e : report.at("exercises"))
        if (e.at("name") == name)
            return e;
    throw std::out_of_range("no exercise " + name + " in the report");
}

const nlohmann::json& test_of(const nlohmann::json& report, const std::string& exercise, const std::string& test)
{
    for (auto const& t : exercise_of(report, exercise).at("tests"))
        if (t.at("name") == test)
            return t;
    throw std::out_of_range("no test " + exercise + "." + test + " in the report");
}

}  // namespace grader::testing
