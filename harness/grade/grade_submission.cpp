#include "grade_submission.hpp"

#include "build/build_cache.hpp"
#include "build/build_shader_program.hpp"
#include "build/build_test_program.hpp"
#include "batch/content_key.hpp"
#include "batch/reference_servers.hpp"
#include "files/temporary_folder.hpp"
#include "files/whole_file.hpp"
#include "grade/exercise_input_key.hpp"
#include "grade/program_turns.hpp"
#include "grade/stub_results.hpp"
#include "cases/seed.hpp"
#include "images/png_files.hpp"
#include "catalog/catalog.hpp"
#include "judge/judge_exercise.hpp"
#include "judge/replayed_renders.hpp"
#include "process/process.hpp"
#include "run/folder_access.hpp"
#include "run/run_test_program.hpp"
#include "run/sandbox.hpp"
#include "run/timed_comparison.hpp"
#include "process/file_lock.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <future>
#include <thread>

#include <unistd.h>

namespace grader {

namespace {

namespace fs = std::filesystem;

ExerciseStatus failure_status(BuildResult::Failure failure)
{
    switch (failure) {
    case BuildResult::Failure::missing_file: return ExerciseStatus::missing;
    case BuildResult::Failure::compile_error: return ExerciseStatus::compile_error;
    case BuildResult::Failure::link_error: return ExerciseStatus::link_error;
    case BuildResult::Failure::harness_error: return ExerciseStatus::harness_error;
    case BuildResult::Failure::none: break;
    }
    return ExerciseStatus::graded;
}

// The first error the compiler gave, as one line, for every test of an exercise that did not build;
// without one at a place in a file (the compiler stopped, a limit), the log's last line.
std::string first_error(const BuildResult& build)
{
    for (Diagnostic const& d : build.diagnostics)
        if (d.severity == "error")
            return "\n" + d.file + (d.line ? ":" + std::to_string(d.line) : "") +
                   (d.column ? ":" + std::to_string(d.column) : "") + ": error: " + d.message;
    std::size_t const end = build.log.find_last_not_of(" \n");
    if (end == std::string::npos)
        return "";
    std::size_t const start = build.log.rfind('\n', end);
    return "\n" + build.log.substr(start == std::string::npos ? 0 : start + 1, end + 1 - (start == std::string::npos ? 0 : start + 1));
}

ExerciseResult every_test_scores_zero(ExerciseResult result, const RubricExercise& rubric, Status status,
                                      const std::string& why)
{
    for (RubricTest const& test : rubric.tests)
        result.tests.push_back({test.name, 0, test.points, status, why, test.visibility, 0, std::nullopt});
    return result;
}

// The harness failed, not the student: every test of the exercise scores nothing and says why,
// and the exercise's status says harness_error. `result` holds what is known of the exercise so far.
ExerciseResult harness_failure(const RubricExercise& rubric, const std::string& what, ExerciseResult result = {})
{
    result.name = rubric.name;
    result.max_score = rubric.max_score();
    result.status = ExerciseStatus::harness_error;
    result.message = what;
    result.tests.clear();
    return every_test_scores_zero(result, rubric, Status::error, "grader error: " + what);
}

// A render test's reference is the committed image (reference_images/NAME/TEST.png), not the
// render made when the harness was built: CI checks that the two agree.
void use_reference_images(ReferenceObservations& reference, const fs::path& folder, const PngFiles& png)
{
    for (auto& [test, observations] : reference) {
        auto const value = observations.values.find(0);
        if (value == observations.values.end() || !value->second.is_object() || !value->second.contains("rgba"))
            continue;
        fs::path const file = folder / (test + ".png");
        if (fs::exists(file))
            value->second = encode(png.read(file));
        else
            observations.error = "no reference image " + file.string() + ": run `grader references`";
    }
}

// An exercise on its way through the flow: built, its untimed tests run, not yet judged.
struct InProgress {
    ExerciseResult result;  // complete when `ready` is false (it failed before running)
    bool ready = false;
    BuildResult build;
    ReferenceObservations reference;
    ReferenceObservations public_references;  // under a seed: the unseeded ones, the renders' committed images
    ProgramRun run;
    RunOptions options;
    // the timed tests' program, where the untimed tests' calls the references of the exercises it
    // builds on: the student's file with the student's own files for them (or why not)
    std::optional<BuildResult> timed_build;
    fs::path timed_dir;
};

std::vector<std::string> tests_of(const RubricExercise& rubric, bool timed)
{
    std::vector<std::string> tests;
    for (RubricTest const& test : rubric.tests)
        if (test.timed == timed)
            tests.push_back(test.name);
    return tests;
}

// Under a seed every test's cases are drawn or moved for the student (cases/seed.hpp): the
// reference is run again on all of them but the timed ones (the renders too, instead of the
// committed images), in the environment the student's program runs in (`environment`: a GL one's,
// graphics_environment()). It writes them to `cases_file` when one is named: what the student's
// program is sent instead of the seed (cases/sent_cases.hpp).
// Where a class shares a build cache, the reference's shaders are kept in `shader_cache`
// (keeping_compiled_shaders): a run that fails with it (an entry under another's name made every
// reference crash: red team 32) runs again without it, and the cache goes. Where the batch keeps
// a server of the reference's runs (`server`, batch/reference_servers.hpp), the run is forked from
// it; one that fails so runs again as a program of its own.
void redraw_reference(const RubricExercise& rubric, const std::vector<std::string>& tests, const ExerciseToolchain& tools,
                      const std::vector<std::string>& environment, std::uint64_t seed, bool renders,
                      const fs::path& shader_cache, const fs::path& server, bool glsl_half, const fs::path& folder,
                      const fs::path& cases_file, ReferenceObservations& reference)
{
    if (tools.reference_program.empty())
        throw std::runtime_error("inputs drawn from a seed need the reference program, which this build has not "
                                 "(a student kit): grade without --seed");
    std::vector<std::string> arguments = {"--seed=" + std::to_string(seed)};
    if (glsl_half)  // a GLSL exercise, or the GLSL half of a C++ one (its renders)
        arguments.push_back("--shaders=" + tools.reference_shaders.string());
    if (!cases_file.empty())
        arguments.push_back("--write-cases=" + cases_file.string());
    fs::create_directories(folder);
    RunOptions options;  // the reference is the grader's own code: it runs unconfined
    options.arguments = arguments;
    options.view.scratch = folder / "scratch";
    auto const run_with = [&](const fs::path& cache, const fs::path& served_by) {
        options.environment = renders ? keeping_compiled_shaders(environment, cache) : std::vector<std::string>{};
        options.server = served_by;
        return run_test_program(tools.reference_program, tests, rubric.limits, options);
    };
    auto const not_completed = [&](const ProgramRun& run) -> std::optional<std::string> {
        for (std::string const& test : tests)
            if (auto const it = run.tests.find(test); it == run.tests.end() || it->second.outcome != TestRun::Outcome::completed)
                return "the reference did not complete " + test + " on the drawn inputs" +
                       (it == run.tests.end() ? "" : ": " + it->second.reason);
        return std::nullopt;
    };
    bool const cached = renders && !shader_cache.empty();
    ProgramRun run = run_with(cached ? shader_cache : fs::path(), server);
    if (!server.empty() && not_completed(run))  // the server may be to blame: started, with the same cache
        run = run_with(cached ? shader_cache : fs::path(), {});
    if (cached && not_completed(run)) {  // the cache may be: without it, emptied for the next to fill
        std::error_code ignored;
        fs::remove_all(shader_cache, ignored);
        run = run_with({}, {});
    }
    if (auto const problem = not_completed(run))
        throw std::runtime_error(*problem);
    for (std::string const& test : tests)
        reference[test] = run.tests.at(test).observations;
    if (!cases_file.empty() && !fs::is_regular_file(cases_file))
        throw std::runtime_error("the reference's program wrote no drawn cases to " + cases_file.string());
}


// What the exercise's test program sees when it runs: its build and its shaders, read-only, and
// a scratch space of its own.
RunOptions running_options(const fs::path& exercise_dir, const Confinement& confinement, bool renders,
                           const fs::path& loader_audit)
{
    RunOptions options;
    options.confinement = confinement;
    options.environment =
        renders ? faulting_in_libraries(graphics_environment(), loader_audit) : std::vector<std::string>{};
    for (char const* folder : {"build", "shaders"}) {
        make_grading_folder(exercise_dir / folder, confinement.group);
        options.view.read_only.push_back(exercise_dir / folder);
    }
    options.view.scratch = exercise_dir / "scratch";
    options.view.graphics = renders;
    return options;
}

// A C++ exercise's test program holds the student's code: a dependent's runs alone, any other
// beside the others but a dependent's (grade/program_turns.hpp). A GLSL exercise's program is the
// harness's own, running the student's shaders, which reach nothing.
ProgramTurns::Turn turn_of(const ExerciseSpec& spec, ProgramTurns& turns)
{
    if (spec.language != Language::cpp)
        return {};
    return spec.depends_on.empty() ? turns.beside_others() : turns.alone();
}

// The files of the exercises it builds on, as the student hands them in: "bresenham.cpp and barycentric.cpp".
std::string own_files_of(const ExerciseSpec& spec)
{
    std::string files;
    for (std::string const& dependency : spec.depends_on)
        files += (files.empty() ? "" : " and ") + dependency + ".cpp";
    return files;
}

// What a class's gradings share for the references' runs.
struct ClassReferences {
    fs::path compiled_shaders;  // their shaders, compiled (keeping_compiled_shaders), in a shared build cache
    fs::path timed_compiled_shaders;  // and their timed programs' (drawn_in_its_own_thread), beside them
    fs::path servers;           // grader batch's servers of their runs under the seeds (batch/reference_servers.hpp)
    fs::path server_of(const ExerciseSpec& spec) const
    {
        return servers.empty() || !has_a_reference_server(spec) ? fs::path() : reference_server_socket(servers, spec.name);
    }
    fs::path timed_server_of(const ExerciseSpec& spec, const ExerciseToolchain& tools) const
    {
        return servers.empty() || !has_a_timed_reference_server(spec, tools) ? fs::path()
                                                                             : timed_reference_server_socket(servers, spec.name);
    }
};


// Phase 1, exercises in parallel: build, then run every test but the timed ones.
InProgress build_and_run(const Toolchain& toolchain, const ExerciseSpec& spec, const RubricExercise& rubric,
                         const fs::path& source_dir, const fs::path& exercise_dir, const PngFiles& png,
                         Confinement confinement, std::uint64_t seed, const fs::path& reference_dir,
                         ProgramTurns& turns, BuildCache* cache, const ClassReferences& references)
{
    if (confinement.isolation != Isolation::none)  // as root: the exercise's folders are its processes' alone
        confinement.group = fresh_grading_group();
    InProgress e;
    ExerciseResult& result = e.result;
    result.name = spec.name;
    result.title = spec.title;
    result.max_score = rubric.max_score();

    make_grading_folder(exercise_dir, confinement.group);  // its users pass through
    bool const glsl = spec.language == Language::glsl;
    bool const renders = spec.renders;
    RunOptions running = running_options(exercise_dir, confinement, renders, toolchain.loader_audit);
    // the student's shaders (a GLSL exercise's, or a C++ one's GLSL half) are checked by the run's
    // first test, compile_shaders: one context and one build of the programs for the check and the tests
    ShaderLines shader_lines;
    e.build = glsl ? prepare_shader_program(toolchain, spec, source_dir, exercise_dir, confinement.group, shader_lines)
                   : build_test_program(toolchain, spec, source_dir, exercise_dir, confinement, cache);
    BuildResult& build = e.build;
    running.executable_key = build.executable_key;
    running.prerequisite_server = build.prerequisite_server;
    running.prerequisite_caller = spec.name;
    bool const checks_shaders = !spec.shader_files.empty();
    if (!glsl && build.ok() && checks_shaders)
        shader_lines = take_student_shaders(spec, source_dir, exercise_dir, build, confinement.group);
    result.graphics = build.graphics;
    result.build_seconds = build.compile_seconds;
    result.built_from_cache = build.from_cache;
    result.objects_from_cache = build.objects_from_cache;
    result.build_log = build.log;
    result.diagnostics = build.diagnostics;
    result.reference_dependencies = build.reference_dependencies;
    result.notes = build.notes;
    auto const build_failed = [&] {
        if (build.ok())
            return false;
        result.status = failure_status(build.failure);
        result.message = build.message;
        result = every_test_scores_zero(result, rubric, Status::error, build.message + first_error(build));
        return true;
    };
    if (build_failed())
        return e;

    try {
        ExerciseToolchain const& tools = toolchain.exercises.at(spec.name);
        e.reference = load_reference_observations(tools.reference_observations);
        use_reference_images(e.reference, tools.reference_images, png);
    } catch (std::exception const& error) {
        result = harness_failure(rubric, error.what(), result);
        return e;
    }

    running.arguments = build.run_arguments;
    std::vector<std::string> const untimed = tests_of(rubric, false);
    // Under a seed the reference answers the drawn cases and renders the drawn scenes: beside the
    // student's program when it is a GLSL exercise's (the harness's own, which reaches nothing;
    // the reference's renders then cost no wall-clock time), before it otherwise.
    std::future<void> redrawn;
    auto const reference_failed = [&] {
        try {
            redrawn.get();
            return false;
        } catch (std::exception const& error) {
            result = harness_failure(rubric, error.what(), result);
            return true;
        }
    };
    // A C++ exercise's program holds the student's code: it is sent the drawn cases, never the seed
    // (cases/sent_cases.hpp), in its build folder, which it reads only. A GLSL exercise's draws them.
    if (seed != 0 && !untimed.empty()) {
        std::string const seed_argument = "--seed=" + std::to_string(seed);
        if (renders)
            e.public_references = e.reference;
        fs::path const cases_file = glsl ? fs::path() : exercise_dir / "build" / "drawn_cases.cbor";
        redrawn = std::async(std::launch::async, [&, cases_file, environment = running.environment] {
            redraw_reference(rubric, untimed, toolchain.exercises.at(spec.name), environment, seed, renders,
                             references.compiled_shaders, references.server_of(spec), !spec.shader_files.empty(),
                             reference_dir, cases_file, e.reference);
        });
        if (!glsl && reference_failed())
            return e;
        running.arguments.push_back(glsl ? seed_argument : "--cases=" + cases_file.string());
        running.prerequisite_arguments = {seed_argument};  // the reference's server: the grader's own
    }
    e.options = running;
    if (!glsl && !build.prerequisite_server.empty() && !tests_of(rubric, true).empty()) {
        // A timed test times the student's code as it runs, not its calls to the references'
        // process (a call of barycentric() per pixel through it is what would be timed): the
        // student's file built again with the student's own files of the exercises it builds on,
        // as a kit builds it. No reference's code reaches it.
        Toolchain own = toolchain;
        own.prerequisite_server.clear();
        e.timed_dir = exercise_dir / "timed";
        make_grading_folder(e.timed_dir, confinement.group);
        e.timed_build = build_test_program(own, spec, source_dir, e.timed_dir, confinement, cache);
        result.build_seconds += e.timed_build->compile_seconds;
        for (std::string const& file : e.timed_build->objects_from_cache)
            if (std::find(result.objects_from_cache.begin(), result.objects_from_cache.end(), file) ==
                result.objects_from_cache.end())
                result.objects_from_cache.push_back(file);
        result.notes.push_back("its timed tests run your " + spec.source_file() + " with your own " + own_files_of(spec) +
                               ": a bug there costs points in them, and only in them");
    }
    {
        ProgramTurns::Turn const turn = turn_of(spec, turns);
        std::vector<std::string> tests = untimed;
        RunOptions options = e.options;
        if (checks_shaders) {
            tests.insert(tests.begin(), "compile_shaders");
            options.first_test_seconds = shader_compile_seconds;
        }
        e.run = run_test_program(build.executable, tests, rubric.limits, options);
    }
    if (checks_shaders) {
        double const seconds_before = build.compile_seconds;
        std::size_t const notes_before = build.notes.size();
        judge_shader_check(spec, shader_lines, e.run.tests.at("compile_shaders"), e.run.output, build);
        e.run.tests.erase("compile_shaders");
        result.graphics = build.graphics;
        result.build_seconds += build.compile_seconds - seconds_before;
        result.build_log = build.log;
        result.diagnostics = build.diagnostics;
        result.notes.insert(result.notes.end(), build.notes.begin() + std::ptrdiff_t(notes_before), build.notes.end());
        if (build_failed()) {
            if (redrawn.valid())
                redrawn.wait();
            return e;
        }
    }
    if (redrawn.valid() && reference_failed())
        return e;
    for (std::string const& note : e.run.notes)
        result.notes.push_back(note);
    e.ready = true;
    return e;
}

// Whether an earlier report's results for the exercise may stand for a grading now (the same input
// key): not where the harness failed, nor where the machine may have decided a test (a timeout, a
// crash, an error, a test run again because the machine was busy: graded again, it may pass), nor
// where they do not fit the rubric's tests and points (a report not this grader's).
bool may_be_kept(const ExerciseResult& earlier, const RubricExercise& rubric)
{
    if (earlier.status == ExerciseStatus::harness_error || earlier.tests.size() != rubric.tests.size())
        return false;
    for (std::string const& note : earlier.notes)
        if (note.find("the machine was busy") != std::string::npos)
            return false;
    double score = 0;
    for (std::size_t k = 0; k < rubric.tests.size(); ++k) {
        TestResult const& test = earlier.tests[k];
        if (test.name != rubric.tests[k].name || test.max_score != rubric.tests[k].points || !(test.score >= 0) ||
            test.score > test.max_score || test.status == Status::timeout || test.status == Status::crashed ||
            (test.status == Status::error && earlier.status == ExerciseStatus::graded))
            return false;
        score += test.score;
    }
    return std::abs(score - earlier.score) < 1e-6;
}


// Phase 2, one exercise at a time and nothing else running: the timed tests, the student's program
// and the reference's in two processes, so that the grader's own parallel work does not weigh on
// either.
void run_timed_tests(InProgress& e, const ExerciseSpec& spec, const RubricExercise& rubric,
                     const ExerciseToolchain& tools, const fs::path& reference_dir, ProgramTurns& turns,
                     const fs::path& timed_lock, const ClassReferences& references)
{
    if (!e.ready)
        return;
    for (RubricTest const& test : rubric.tests) {
        if (!test.timed)
            continue;
        if (tools.timed_reference_program.empty()) {
            e.run.tests[test.name] = TestRun::stopped(TestRun::Outcome::error,
                                                      "this grader has no reference program to time yours against");
            continue;
        }
        TimedProgram student{e.build.executable, e.options};
        if (e.timed_build) {  // with the student's own files of the exercises it builds on (build_and_run)
            if (!e.timed_build->ok()) {
                std::string const own_files = own_files_of(spec);
                e.run.tests[test.name] = TestRun::stopped(
                    TestRun::Outcome::error,
                    "the speed test times your " + spec.source_file() + " with your own " + own_files +
                        " (never the reference's code in your program), and they did not build: " +
                        e.timed_build->message + first_error(*e.timed_build) +
                        "\n(the other tests call the reference's functions instead: they do not depend on it)");
                continue;
            }
            student.executable = e.timed_build->executable;
            student.options.executable_key = e.timed_build->executable_key;
            student.options.prerequisite_server.clear();
            student.options.prerequisite_arguments.clear();
            student.options.view.read_only.push_back(e.timed_dir / "build");
        }
        student.options.view.single_process = true;  // its time is all of its work
        student.options.environment = drawn_in_its_own_thread(student.options.environment);
        TimedProgram reference{tools.timed_reference_program, {}};
        for (std::string const& argument : e.options.arguments)  // its inputs come with each block
            if (argument.rfind("--cases=", 0) != 0 && argument.rfind("--shaders=", 0) != 0)
                reference.options.arguments.push_back(argument);
        if (spec.language == Language::glsl)  // the same program as the student's, with the reference's shaders
            reference.options.arguments.push_back("--shaders=" + tools.reference_shaders.string());
        reference.options.environment = drawn_in_its_own_thread(e.options.environment);
        // a GL reference's optimised shaders kept for the class's next gradings, as its untimed
        // runs' are: its frames are the same code, loaded rather than compiled before the blocks
        bool const cached = spec.renders && !references.timed_compiled_shaders.empty();
        if (cached)
            reference.options.environment =
                keeping_compiled_shaders(reference.options.environment, references.timed_compiled_shaders);
        reference.options.view.scratch = reference_dir / "timed";
        reference.options.server = references.timed_server_of(spec, tools);  // grader batch's, if any
        TimedSettings settings;
        settings.hopeless_ratio = 3 * test.speed.zero_marks_at;
        settings.wrong_answers = [&](const TimedBlock& block) { return timed_block_is_wrong(spec, test, block); };
        settings.settled = [&](const std::vector<TimedBlock>& blocks) {
            return timed_blocks_earn_full_marks(spec, test, blocks) || timed_blocks_earn_no_marks(test, blocks);
        };
        settings.take_turn = [&] { return timed_lock.empty() ? FileLock() : FileLock(timed_lock); };
        auto const start = Clock::now();
        ProgramTurns::Turn const turn = turn_of(spec, turns);
        Limits limits = rubric.limits;  // a block's CPU time, where the speed test bounds it more tightly
        if (test.speed.block_time_s)
            limits.time_s = std::min(limits.time_s, *test.speed.block_time_s);
        TestRun& run = e.run.tests[test.name] = run_timed_test(student, reference, test.name, limits, settings, e.run.output);
        if ((cached || !reference.options.server.empty()) && run.outcome != TestRun::Outcome::completed &&
            run.reason.find("the reference ") != std::string::npos) {
            // what failed may be the cache (red team 32's entries under others' names), or the
            // server: without either
            std::error_code ignored;
            if (cached)
                fs::remove_all(references.timed_compiled_shaders, ignored);
            reference.options.environment = drawn_in_its_own_thread(e.options.environment);
            reference.options.server.clear();
            run = run_timed_test(student, reference, test.name, limits, settings, e.run.output);
        }
        if (e.timed_build && run.outcome != TestRun::Outcome::completed)
            run.reason += "\n(the speed test's program is your " + spec.source_file() + " with your own " +
                          own_files_of(spec) + ", which the other tests do not run)";
        e.run.seconds += seconds_since(start);
        e.run.starts += 1;
    }
}

// Phase 3: the judge.
ExerciseResult judge(InProgress& e, const ExerciseSpec& spec, const RubricExercise& rubric)
{
    if (!e.ready)
        return e.result;
    ExerciseResult& result = e.result;
    result.run_seconds = e.run.seconds;
    result.program_output = e.run.output;
    result.program_starts = e.run.starts;
    result.tests = judge_exercise(spec, rubric, e.run, e.reference);
    refuse_public_renders(result.tests, e.public_references, rubric);
    for (TestResult const& test : result.tests)
        result.score += test.score;
    return result;
}



}  // namespace

bool handed_out_untouched(const ExerciseSpec& exercise, const fs::path& source_dir, const fs::path& stubs)
{
    for (std::string const& file : exercise.submitted_files()) {
        std::error_code ec, ec2;
        if (!fs::is_regular_file(fs::symlink_status(source_dir / file, ec)))  // a link is refused by the build
            return false;
        std::uintmax_t const size = fs::file_size(source_dir / file, ec), stub_size = fs::file_size(stubs / file, ec2);
        if (ec || ec2 || size != stub_size || read_whole_file(source_dir / file) != read_whole_file(stubs / file))
            return false;
    }
    return !exercise.submitted_files().empty();
}

std::uint64_t drawing_seed(const std::string& student, const ExerciseSpec& exercise, const fs::path& source_dir,
                           const fs::path& solutions)
{
    if (student.empty())
        return 0;
    std::vector<fs::path> files;
    for (std::string const& file : exercise.submitted_files())
        files.push_back(source_dir / file);
    std::string const secret = fs::is_directory(solutions) ? folder_key(solutions) : "";
    return cases::seed_of(student + "\n" + exercise.name + "\n" + files_key(files) + "\n" + secret);
}

Report grade_submission(const Toolchain& toolchain, const Rubric& rubric, const GradeOptions& options)
{
    auto const start = Clock::now();
    std::vector<const RubricExercise*> chosen;
    for (RubricExercise const& exercise : rubric.exercises)
        if (options.exercises.empty() ||
            std::find(options.exercises.begin(), options.exercises.end(), exercise.name) != options.exercises.end())
            chosen.push_back(&exercise);

    TemporaryFolder const work("grader", options.keep_work_dir);  // removed on the way out, unless kept
    fs::path const& work_dir = work.path();
    Report report;
    report.source = options.source_dir.string();
    report.rubric = rubric.path.string();
    report.exercises.resize(chosen.size());

    PngFiles const png(toolchain.png_module);
    // what a confined process may see: the harness's public files, and its own (run/sandbox.hpp);
    // the grader's folders, where the allow-list would show them, look empty
    Confinement confinement{options.isolation, std::nullopt, toolchain.public_paths, options.also_hidden};
    confinement.masked.insert(confinement.masked.end(), {toolchain.repository, toolchain.build_directory, work_dir});
    report.isolation = describe(options.isolation);
    if (options.isolation != Isolation::none && geteuid() == 0) {  // its users of their own must reach them
        check_reachable_by_others(toolchain.public_paths);
        // and their work folders (red team 30: a TMPDIR under /root made every build fail, as the student's)
        check_reachable_by_others({work_dir}, "the grading's work folder", work_folder_advice);
    }
    if (options.isolation == Isolation::users) {  // an allow-list made of permissions (run/folder_access.hpp)
        for (fs::path const& folder : {toolchain.repository, toolchain.build_directory})
            for (std::string const& note : close_to_other_users(folder, toolchain.public_paths))
                report.notes.push_back(note);
        for (fs::path const& folder : options.also_hidden)
            for (std::string const& note : close_to_other_users(folder, {}))
                report.notes.push_back(note);
    }
    // the reference's runs on the drawn inputs, and its timed runs: the grader's, seen by no one
    cases::set_seed(0);
    std::string untouched;  // the stubs as handed out: nothing of the student's to draw cases against
    // and those whose prerequisites' files are too: the same results for every student, in a class
    // graded once (stub_results.hpp; a dependent's key holds its prerequisites' files, which would
    // otherwise give it an entry for every student's own)
    std::vector<bool> shared_stub(chosen.size());
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        const RubricExercise* exercise = chosen[k];
        ExerciseSpec const& spec = *find_exercise(exercise->name);
        fs::path const stub_folder = toolchain.repository / "exercises";
        bool const as_handed_out = handed_out_untouched(spec, options.source_dir, stub_folder);
        bool const stubs = !options.seed.empty() && as_handed_out;
        shared_stub[k] = as_handed_out &&
                         std::all_of(spec.depends_on.begin(), spec.depends_on.end(), [&](const std::string& dependency) {
                             ExerciseSpec const* prerequisite = find_exercise(dependency);
                             return prerequisite && handed_out_untouched(*prerequisite, options.source_dir, stub_folder);
                         });
        cases::set_exercise_seed(exercise->name, stubs ? 0 : drawing_seed(options.seed, spec, options.source_dir,
                                                                          toolchain.repository / "solutions"));
        if (stubs)
            untouched += (untouched.empty() ? "" : ", ") + exercise->name;
    }
    if (!untouched.empty())
        report.notes.push_back(untouched + ": your files are the stubs as handed out, graded on the public cases "
                               "(nothing drawn for you)");
    report.seed = options.seed;
    // what decides each exercise's results; those the earlier report holds for the same inputs are kept
    std::string const harness = options.harness_key.empty() ? harness_key(toolchain) : options.harness_key;
    std::vector<std::string> input_keys(chosen.size());
    std::vector<std::optional<ExerciseResult>> kept(chosen.size());
    std::vector<std::string> kept_names;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        std::string const& name = chosen[k]->name;
        input_keys[k] = exercise_input_key(harness, *find_exercise(name), rubric, options.source_dir,
                                           cases::seed(name), report.isolation);
        if (!options.previous)
            continue;
        for (ExerciseResult const& earlier : options.previous->exercises)
            if (earlier.name == name && !earlier.input_key.empty() && earlier.input_key == input_keys[k] &&
                may_be_kept(earlier, *chosen[k]) && !kept[k]) {
                kept[k] = earlier;
                kept[k]->kept = true;
                kept_names.push_back(name);
            }
    }
    if (!kept_names.empty()) {
        std::string names;
        for (std::string const& name : kept_names)
            names += (names.empty() ? "" : ", ") + name;
        report.notes.push_back("kept from the earlier report, nothing run (their files, their part of the rubric and "
                               "the grader are the same): " + names);
    }
    // the objects and test programs shared by content: the grader's alone, seen by no confined process
    // Unconfined, the students' code runs as the grader and could change the cache's entries: it
    // keeps a cache of this grading's own (red team 29). What a compile sees (the sandbox's level,
    // the folders hidden) is part of every entry's key: an object made where more was seen is not
    // handed to a grading that sees less.
    std::optional<BuildCache> cache;
    ClassReferences references;  // in a shared cache: the references' compiled shaders, for the class's next gradings
    references.servers = options.reference_servers;
    fs::path stub_results;       // and the untouched stubs' results (grade/stub_results.hpp)
    if (!options.no_build_cache) {
        bool const shared = !options.build_cache.empty() && options.isolation != Isolation::none;
        if (!options.build_cache.empty() && !shared)
            report.notes.push_back("the build cache " + options.build_cache.string() +
                                   " was not used: unconfined, the code graded could change it");
        fs::path const folder = shared ? options.build_cache : work_dir / ".build-cache";
        if (!shared)  // this grading's own, empty at its start, whatever a kept work folder held (red team 30)
            fs::remove_all(folder);
        std::string view = "\nsandbox " + report.isolation;
        for (fs::path const& hidden : options.also_hidden)
            view += "\nhidden " + std::to_string(hidden.string().size()) + " " + hidden.string();
        try {
            cache.emplace(folder, harness + view, options.build_cache_bytes);
            confinement.masked.push_back(folder);
            if (shared) {
                references.compiled_shaders = folder / reference_shaders_folder();
                references.timed_compiled_shaders =
                    folder / reference_shaders_folder(drawn_in_its_own_thread(graphics_environment()));
                stub_results = folder / "stub-results";
            }
        } catch (std::exception const& e) {  // a cache only saves time: the grading goes on without
            report.notes.push_back(std::string(e.what()) + "; every file was compiled");
        }
    }
    if (!stub_results.empty()) {
        std::string names;
        for (std::size_t k = 0; k < chosen.size(); ++k)
            if (shared_stub[k] && !kept[k])
                if (std::optional<ExerciseResult> stored = stored_stub_results(stub_results, chosen[k]->name, input_keys[k]);
                    stored && may_be_kept(*stored, *chosen[k])) {
                    kept[k] = std::move(stored);
                    names += (names.empty() ? "" : ", ") + chosen[k]->name;
                }
        if (!names.empty())
            report.notes.push_back(names + ": the stubs as handed out, graded once for the class (the same files, "
                                           "cases and grader for every student): their results taken, nothing run");
    }
    fs::path const reference_dir = work_dir / ".references";
    fs::create_directories(reference_dir);
    fs::permissions(reference_dir, fs::perms::owner_all, fs::perm_options::replace);
    if (options.isolation != Isolation::none && geteuid() == 0)  // each exercise's users pass through
        fs::permissions(work_dir, fs::perms(0711), fs::perm_options::replace);  // it to their folder; none lists it

    // Confined, the exercises that call no reference go first, the dependents after them (their
    // programs alone, grade/program_turns.hpp): what a dependent's program could leave behind
    // where a later program finds it (the page cache of a file both may read: red team) reaches
    // no program that runs later and would profit from the references' answers.
    bool const confined = options.isolation != Isolation::none;
    ProgramTurns turns(confined, options.program_lock, options.turn_waits);
    std::vector<std::vector<std::size_t>> groups(confined ? 2 : 1);
    for (std::size_t k = 0; k < chosen.size(); ++k)
        if (!kept[k])
            groups[confined && !find_exercise(chosen[k]->name)->depends_on.empty() ? 1 : 0].push_back(k);
    std::vector<InProgress> progress(chosen.size());
    std::vector<bool> failed(chosen.size(), false);  // the harness failed in phase 2: no judge
    int const jobs = std::max(1, options.jobs > 0 ? options.jobs : int(std::thread::hardware_concurrency()));
    for (std::vector<std::size_t> const& group : groups) {
        // phase 1, exercises in parallel: build, and run the untimed tests
        std::atomic<std::size_t> next{0};
        auto worker = [&] {
            for (std::size_t n; (n = next++) < group.size();) {
                std::size_t const k = group[n];
                RubricExercise const& exercise = *chosen[k];
                try {
                    progress[k] = build_and_run(toolchain, *find_exercise(exercise.name), exercise, options.source_dir,
                                                work_dir / exercise.name, png, confinement, cases::seed(exercise.name),
                                                reference_dir / exercise.name, turns, cache ? &*cache : nullptr,
                                                references);
                } catch (std::exception const& e) {
                    progress[k].result = harness_failure(exercise, e.what());
                    progress[k].ready = false;
                }
            }
        };
        std::vector<std::thread> workers;
        for (int w = 0; w < std::min<int>(jobs, int(group.size())); ++w)
            workers.emplace_back(worker);
        for (std::thread& w : workers)
            w.join();

        // phase 2, one at a time: the timed tests alone (each timed while this grader holds the
        // timed lock, its programs started before: run/timed_comparison.hpp)
        for (std::size_t k : group) {
            RubricExercise const& exercise = *chosen[k];
            try {
                run_timed_tests(progress[k], *find_exercise(exercise.name), exercise,
                                toolchain.exercises.at(exercise.name), reference_dir / exercise.name, turns,
                                options.timed_lock, references);
            } catch (std::exception const& e) {
                report.exercises[k] = harness_failure(exercise, e.what());
                failed[k] = true;
            }
        }
    }

    // phase 3, in order: the judge
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        RubricExercise const& exercise = *chosen[k];
        if (kept[k]) {
            report.exercises[k] = std::move(*kept[k]);
        } else if (!failed[k]) {
            try {
                report.exercises[k] = judge(progress[k], *find_exercise(exercise.name), exercise);
            } catch (std::exception const& e) {
                report.exercises[k] = harness_failure(exercise, e.what());
            }
        }
        report.exercises[k].input_key = input_keys[k];
        if (!stub_results.empty() && shared_stub[k] && !kept[k] && !failed[k] && may_be_kept(report.exercises[k], exercise))
            store_stub_results(stub_results, report.exercises[k], png);
        if (options.on_exercise_graded)
            options.on_exercise_graded(report.exercises[k]);
    }

    for (ExerciseResult const& exercise : report.exercises) {
        report.score += exercise.score;
        report.max_score += exercise.max_score;
    }
    report.execution_time = seconds_since(start);
    return report;
}

}  // namespace grader
