#include "grade_class.hpp"

#include "batch/student_problems.hpp"

#include "batch/content_key.hpp"
#include "batch/progress.hpp"
#include "batch/reference_servers.hpp"
#include "batch/rescore.hpp"
#include "files/strict_json.hpp"
#include "files/temporary_folder.hpp"
#include "files/text_files.hpp"
#include "files/whole_file.hpp"
#include "grade/exercise_input_key.hpp"
#include "report/report_json.hpp"
#include "report/reports.hpp"
#include "process/process.hpp"
#include "run/sandbox.hpp"
#include "toolchain/toolchain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <thread>

namespace grader {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr std::size_t log_cap = 1 << 20;

json taken_json(const SubmissionSource& source, const Taken& taken)
{
    json files = json::array();
    for (TakenFile const& f : taken.files)
        files.push_back({{"file", f.file}, {"from", f.from}});
    return {{"source", source.path.string()}, {"entry", stem_as_hex(submission_stem(source.path, source.archive))},
            {"archive", source.archive}, {"root", taken.root},
            {"taken", files},          {"missing", taken.missing},       {"ignored", taken.ignored},
            {"passed_over", taken.passed_over}, {"problem", taken.problem}};
}

// The grader and what it grades with: its program, its toolchain, the reference observations.
std::string grader_key(const BatchOptions& options)
{
    std::vector<fs::path> files = {options.grader_program, options.toolchain_file};
    for (auto const& [name, tools] : load_toolchain(options.toolchain_file).exercises)
        files.push_back(tools.reference_observations);
    return files_key(files);
}

struct Keys {
    std::string submission, rubric, rubric_run, grader, exercises;
    std::string sandbox;  // the level the grading ran at (auto chosen): results unconfined do not stand for confined ones
    json to_json() const
    {
        return {{"submission", submission}, {"rubric", rubric},     {"rubric_run", rubric_run},
                {"grader", grader},         {"exercises", exercises}, {"sandbox", sandbox}};
    }
};

// Why the student is graded (again), or "unchanged", or "points changed" (scored again, not run).
std::string state_of(const json& previous, const Keys& now, bool have_report, bool regrade)
{
    if (previous.is_null() || !have_report)
        return "new";
    if (previous.value("submission", "") != now.submission)
        return "submission changed";
    if (previous.value("exercises", "") != now.exercises)
        return "rubric changed";
    if (previous.value("rubric", "") != now.rubric)  // its points only: re-scored without running (batch/rescore.hpp)
        return previous.value("rubric_run", "") == now.rubric_run && previous.value("grader", "") == now.grader && !regrade
                   ? "points changed"
                   : "rubric changed";
    if (previous.value("grader", "") != now.grader)
        return "grader changed";
    if (previous.value("sandbox", "") != now.sandbox)
        return "sandbox changed";
    return regrade ? "regraded" : "unchanged";
}

// A report a run before this one left: none when it is not there or no longer reads (a grader of
// another version wrote it), and then the student is graded again.
std::optional<Report> stored_report(const fs::path& path)
{
    try {
        return read_report(path);
    } catch (JsonShapeError const&) {
        return std::nullopt;
    }
}

// What the batch decides once for all its graders.
struct ForEveryGrader {
    int exercise_jobs = 1;
    Isolation isolation = Isolation::none;  // chosen here: bubblewrap is not tried again by each grader
    std::string harness_key;                // its files read here, not by each grader (grade/exercise_input_key.hpp)
    fs::path reference_servers;             // empty: none
};

std::string sandbox_argument(Isolation isolation)
{
    return isolation == Isolation::bubblewrap ? "bubblewrap" : isolation == Isolation::users ? "users" : "off";
}

std::vector<std::string> grade_arguments(const BatchOptions& options, const Rubric& rubric, const fs::path& folder,
                                         const ForEveryGrader& every, const fs::path& earlier_report)
{
    std::vector<std::string> argv = {options.grader_program.string(), "grade",
                                     "--source", (folder / "submission").string(),
                                     "--out", folder.string(),
                                     "--rubric", rubric.path.string(),
                                     "--jobs", std::to_string(every.exercise_jobs),
                                     "--sandbox", sandbox_argument(every.isolation), "--sandbox-tried",
                                     "--harness-key", every.harness_key,
                                     "--color", "never", "--none-handed-in-is-graded",
                                     "--hide", fs::absolute(options.class_folder).string(),
                                     "--hide", fs::absolute(options.out).string(),
                                     "--timed-lock", (options.out / ".timed-tests.lock").string(),
                                     "--program-lock", (options.out / ".test-programs.lock").string()};
    for (std::string const& e : options.exercises)
        argv.insert(argv.end(), {"--exercise", e});
    if (options.seed_per_student)
        argv.insert(argv.end(), {"--seed", fs::path(folder).filename().string()});
    if (options.no_build_cache)
        argv.push_back("--no-cache");
    else if (!options.build_cache.empty())  // a file compiled once for the class
        argv.insert(argv.end(), {"--cache", options.build_cache.string(), "--cache-mb", std::to_string(options.build_cache_mb)});
    if (!earlier_report.empty())  // the exercises whose files did not change keep their results
        argv.insert(argv.end(), {"--reuse", earlier_report.string()});
    if (!every.reference_servers.empty())
        argv.insert(argv.end(), {"--reference-servers", every.reference_servers.string()});
    return argv;
}

void grade_one(StudentOutcome& student, const BatchOptions& options, const Rubric& rubric, const ForEveryGrader& every)
{
    fs::path const folder = options.out / "students" / student.source.student;
    fs::path const report_path = folder / "report.json";
    std::optional<Report> const previous_report = stored_report(report_path);
    // a submission handed in again: its earlier report aside (no report.json stands until the new
    // one is written), its images kept for the exercises that do not change
    fs::path const earlier_report = folder / "earlier-report.json";
    bool const reuse = student.state == "submission changed" && previous_report && !options.regrade;
    fs::remove(earlier_report);
    if (reuse) {
        fs::rename(report_path, earlier_report);
    } else {
        fs::remove(report_path);
        fs::remove_all(folder / "images");
    }
    fs::remove(folder / "key.json");

    // a temporary folder of its own, removed once it has ended: a grader killed at its timeout
    // cannot remove its work folders itself
    TemporaryFolder const temporary("grader-student");
    fs::permissions(temporary.path(), fs::perms(0711), fs::perm_options::replace);  // its confined users pass through
    SpawnOptions spawn;
    spawn.argv = grade_arguments(options, rubric, folder, every, reuse ? earlier_report : fs::path());
    spawn.environment = minimal_environment();
    spawn.environment.push_back("TMPDIR=" + temporary.path().string());
    spawn.environment.push_back("GRADER_TOOLCHAIN=" + options.toolchain_file.string());
    spawn.environment.push_back("NO_COLOR=1");
    spawn.environment.push_back(malloc_in_huge_pages);  // the grader's own time is not measured
    spawn.after_exit = kill_what_a_grader_left;  // what a grader killed at its timeout could not end
    // its waits for other students' turns (a dependent runs alone) are not its time: red team 11's
    // dependent that slept in its calls held the turn for minutes, and the students graded beside
    // it were stopped at their timeout; at most three timeouts more
    fs::path const waits = temporary.path() / "turn-waits";
    spawn.argv.insert(spawn.argv.end(), {"--turn-waits", waits.string()});
    double const most_waited = 3 * options.seconds_per_submission;
    spawn.more_wall_seconds = [waits, most_waited] {
        std::optional<std::string> const text = read_whole_file(waits);
        double const waited = text ? std::atof(text->c_str()) : 0.0;
        return std::clamp(waited, 0.0, most_waited);
    };
    CommandResult const run = run_command(spawn, options.seconds_per_submission, log_cap);
    fs::remove(earlier_report);
    write_text(folder / "grader.log", run.output);
    student.seconds = run.wall_seconds;

    std::string unreadable;
    try {
        student.report = read_report(report_path);
    } catch (JsonShapeError const& e) {
        unreadable = e.what();
    }
    if (run.timed_out)
        student.error = "its grader was still running after " + duration_text(options.seconds_per_submission);
    else if (!unreadable.empty())
        student.error = "its report does not read: " + unreadable;
    else if (!run.succeeded() || !student.report)
        student.error = fmt::format("its grader failed ({} {}): see {}", run.status.signaled ? "signal" : "exit code",
                                    run.status.code, (folder / "grader.log").string());
    student.failed = !student.error.empty();
    if (student.failed) {
        student.report.reset();
        return;
    }
    if (previous_report)
        student.changes = score_changes(*previous_report, *student.report);
}

// The stored report scored by the new points, written with the new fingerprints; false when it
// cannot be (batch/rescore.hpp), and then the student is graded again.
bool rescore_stored(StudentOutcome& s, const Rubric& rubric, const fs::path& folder, const Keys& keys)
{
    std::optional<Report> const previous = stored_report(folder / "report.json");
    std::optional<Report> rescored = previous ? rescore(*previous, rubric) : std::nullopt;
    if (!rescored)
        return false;
    s.changes = score_changes(*previous, *rescored);
    s.report = std::move(rescored);
    write_report(*s.report, folder / "report.json");
    write_text(folder / "grader.log",  // through no link, as every file of the grader's
               read_whole_file(folder / "grader.log").value_or("") +
                   fmt::format("\nre-scored from this report by {}, nothing run: {:g}/{:g}\n", rubric.path.string(),
                               s.report->score, s.report->max_score));
    write_text(folder / "key.json", keys.to_json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    return true;
}

std::string outcome_line(const StudentOutcome& s)
{
    if (s.failed)
        return fmt::format("{}: FAILED, {}", s.source.student, s.error);
    if (!s.taken.problem.empty())  // nothing taken: nothing graded
        return printable(fmt::format("{}: not graded: {}", s.source.student, s.taken.problem));
    std::string line = fmt::format("{}: {:g}/{:g}", s.source.student, s.report->score, s.report->max_score);
    std::size_t const kept = std::size_t(std::count_if(s.report->exercises.begin(), s.report->exercises.end(),
                                                       [](const ExerciseResult& e) { return e.kept; }));
    if (s.state != "new")
        line += " (" + s.state + (s.changes.empty() ? "" : fmt::format(", {} test{} moved", s.changes.size(), s.changes.size() == 1 ? "" : "s")) +
                (kept == 0 || s.state != "submission changed" ? "" : fmt::format(", {} exercise{} kept", kept, kept == 1 ? "" : "s")) + ")";
    for (StudentProblem const& p : problems_of(s))  // those of the exercises graded
        if (p.kind == "files missing")
            line += fmt::format(", {} file{} missing", p.where.size(), p.where.size() == 1 ? "" : "s");
    if (!s.error.empty())
        line += "; " + s.error;
    return printable(line);  // a name, a problem of its archive: the student's bytes (red team 11)
}

}  // namespace

BatchResult grade_class(const Rubric& rubric, const BatchOptions& options)
{
    auto const start = Clock::now();
    BatchResult result;
    EarlierNames const earlier = earlier_names(options.out / "students");
    std::vector<SubmissionSource> sources =
        find_submissions(options.class_folder, result.ignored, options.shards > 1 ? EarlierNames{} : earlier);
    if (options.shards > 1) {
        std::vector<SubmissionSource> mine;
        for (std::size_t k = std::size_t(options.shard - 1); k < sources.size(); k += std::size_t(options.shards))
            mine.push_back(sources[k]);
        keep_clear_of_others(mine, sources, earlier);
        sources = std::move(mine);
    }
    result.shard = fmt::format("{}/{}", options.shard, options.shards);
    fs::create_directories(options.out / "students");

    std::string exercises;
    for (std::string const& e : options.exercises)
        exercises += e + ",";
    exercises += options.seed_per_student ? "seeded" : "";  // a change of seeds grades everyone again
    std::string const rubric_key = files_key({rubric.path}), run_key = rubric_run_key(rubric.path),
                      graders_key = grader_key(options);
    Isolation const isolation = choose_isolation(options.sandbox);
    std::string const sandbox = describe(isolation);

    // stage 0, here and in order: take each submission's files, and decide who is graded
    std::vector<StudentOutcome>& students = result.students;
    for (SubmissionSource const& source : sources) {
        StudentOutcome s;
        s.source = source;
        fs::path const folder = options.out / "students" / source.student;
        try {  // a full disk, a folder that cannot be written: this student's trouble only
            s.taken = take_submission(source, options.out / ".unpacked" / source.student, folder / "submission");
            write_text(folder / "taken.json", taken_json(source, s.taken).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
            Keys const keys{folder_key(folder / "submission"), rubric_key, run_key, graders_key, exercises, sandbox};
            s.state = state_of(read_json_or_null(folder / "key.json"), keys, fs::exists(folder / "report.json"), options.regrade);
            if (s.state == "unchanged" && !(s.report = stored_report(folder / "report.json")))
                s.state = "new";
            if (s.state == "points changed" && !rescore_stored(s, rubric, folder, keys))
                s.state = "rubric changed";
        } catch (std::exception const& e) {
            s.state = "new";
            s.failed = true;
            s.error = std::string("its files could not be taken: ") + e.what();
            s.report.reset();
        }
        students.push_back(std::move(s));
    }
    fs::remove_all(options.out / ".unpacked");

    std::vector<std::size_t> to_grade;
    for (std::size_t k = 0; k < students.size(); ++k)
        if (students[k].state != "unchanged" && students[k].state != "points changed" && !students[k].failed)
            to_grade.push_back(k);
    int const cores = int(std::max(1u, std::thread::hardware_concurrency()));
    int const jobs = std::max(1, std::min<int>(options.jobs > 0 ? options.jobs : cores, int(to_grade.size())));
    ForEveryGrader every;
    every.exercise_jobs = std::max(1, cores / jobs);
    every.isolation = isolation;
    Toolchain const toolchain = load_toolchain(options.toolchain_file);  // for the servers and the harness's key

    // stage 1, in parallel: a grader per submission, the references' runs under its seed forked
    // from the batch's servers (batch/reference_servers.hpp). None unconfined: the students' code
    // would run as the grader, and could put a server of its own in their place, as it could
    // rewrite a shared build cache.
    std::optional<ReferenceServers> servers;
    if (options.seed_per_student && !to_grade.empty() && isolation != Isolation::none) {
        std::vector<std::string> names = options.exercises;
        if (names.empty())
            for (RubricExercise const& exercise : rubric.exercises)
                names.push_back(exercise.name);
        try {
            servers.emplace(toolchain, names);
            result.reference_servers = servers->described();
        } catch (std::exception const& e) {  // they only save time: each run is a program of its own
            result.reference_servers = std::string("The references' runs under the seeds: each a program of its own (") +
                                       e.what() + ")";
        }
    }
    every.reference_servers = servers && servers->size() > 0 ? servers->folder() : fs::path();
    if (!to_grade.empty())
        every.harness_key = harness_key(toolchain);
    Progress progress(to_grade.size(), stderr,
                      std::size_t(std::count_if(students.begin(), students.end(),
                                                [](const StudentOutcome& s) { return s.state == "points changed" && !not_graded(s); })));
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t k; (k = next++) < to_grade.size();) {
            StudentOutcome& s = students[to_grade[k]];
            try {
                grade_one(s, options, rubric, every);
            } catch (std::exception const& e) {
                s.failed = true;
                s.error = e.what();
            }
            if (!s.failed) {
                fs::path const folder = options.out / "students" / s.source.student;
                Keys const keys{folder_key(folder / "submission"), rubric_key, run_key, graders_key, exercises, sandbox};
                try {
                    write_text(folder / "key.json", keys.to_json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
                } catch (std::exception const& e) {  // graded, but the next run grades it again
                    s.error = std::string("graded, but its fingerprints were not kept: ") + e.what();
                }
            }
            progress.done(outcome_line(s));
        }
    };
    std::vector<std::thread> workers;
    for (int k = 0; k < jobs && !to_grade.empty(); ++k)
        workers.emplace_back(worker);
    for (std::thread& w : workers)
        w.join();
    progress.finish();
    result.seconds = seconds_since(start);
    return result;
}

}  // namespace grader
