// grader batch and grader merge: a class, on one machine or in shards.
#include "commands.hpp"

#include "report/reports.hpp"

#include "batch/class_report_html.hpp"
#include "batch/class_speed_chart.hpp"
#include "batch/class_summary.hpp"
#include "batch/grade_class.hpp"
#include "batch/merge_shards.hpp"
#include "batch/student_problems.hpp"
#include "files/strict_json.hpp"
#include "run/folder_access.hpp"
#include "run/sandbox.hpp"
#include "similarity/similarity_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include <unistd.h>

namespace grader::cli {

namespace {

// "i/N", 1 <= i <= N
std::pair<int, int> parse_shard(const std::string& text)
{
    int index = 0, count = 0;
    char rest = 0;
    if (std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &rest) != 2 || count < 1 || index < 1 || index > count)
        throw UsageError("--shard " + text + ": not i/N with 1 <= i <= N (e.g. --shard 2/8)");
    return {index, count};
}

void print_batch_outcome(const grader::BatchResult& result, const fs::path& out)
{
    std::size_t failed = 0, unchanged = 0, rescored = 0, changes = 0;  // (each submission counted once)
    for (grader::StudentOutcome const& s : result.students) {
        bool const not_graded = grader::not_graded(s);
        failed += not_graded;
        unchanged += !not_graded && s.state == "unchanged";
        rescored += !not_graded && s.state == "points changed";
        changes += s.changes.size();
    }
    for (std::string const& name : result.ignored) {
        std::string const link = grader::link_not_followed;
        bool const is_link = name.size() > link.size() && name.compare(name.size() - link.size(), link.size(), link) == 0;
        if (is_link)
            fmt::print("not a submission (a link in the class folder is not followed): {}\n",
                       grader::printable(name.substr(0, name.size() - link.size())));
        else
            fmt::print("not a submission (neither a folder nor an archive): {}\n", grader::printable(name));
    }
    for (grader::StudentOutcome const& s : result.students)
        if (grader::not_graded(s))
            fmt::print("not graded: {}: {}\n", grader::printable(s.source.student),
                       grader::printable(s.failed ? s.error : s.taken.problem));
    fmt::print("{} submission{}: {} graded, {}{} unchanged since the last run, {} not graded\n", result.students.size(),
               result.students.size() == 1 ? "" : "s",
               result.students.size() - unchanged - rescored - failed,
               rescored ? fmt::format("{} re-scored from their stored results (only points changed), ", rescored) : "",
               unchanged, failed);
    // the problems, by kind, with whom they concern
    std::map<std::string, std::vector<std::string>> by_kind;
    for (grader::StudentOutcome const& s : result.students)
        for (grader::StudentProblem const& p : grader::problems_of(s))
            by_kind[p.kind].push_back(grader::printable(s.source.student));
    std::string problems;
    for (std::string const& kind : grader::problem_kinds())
        if (auto const it = by_kind.find(kind); it != by_kind.end()) {
            std::vector<std::string> const& who = it->second;
            std::string names;
            for (std::size_t k = 0; k < who.size() && k < 5; ++k)
                names += (k ? ", " : "") + who[k];
            if (who.size() > 5)
                names += fmt::format(" and {} more", who.size() - 5);
            problems += fmt::format("{}{} {} ({})", problems.empty() ? "" : "; ", who.size(), kind, names);
        }
    if (!problems.empty())
        fmt::print("Problems: {} (the state and problems columns of summary.csv)\n", problems);
    if (changes)
        fmt::print("{} test scores moved since the last run: {}\n", changes, (out / "changes.txt").string());
    fmt::print("Class report: {}\nTables: {} and summary.json\n", (out / "index.html").string(),
               (out / "summary.csv").string());
}

// A submission of which nothing could be graded (no report, an archive that cannot be read): the
// batch's exit status says so.
bool any_not_graded(const grader::BatchResult& result)
{
    return std::any_of(result.students.begin(), result.students.end(), [](auto const& s) { return grader::not_graded(s); });
}

// The batch's similarity report, of the students it took files from; what the class report and the
// terminal say of it. A shard sees part of the class: `grader merge` writes it for the whole.
std::string batch_similarity(const grader::BatchResult& result, const grader::Rubric& rubric,
                             const grader::Toolchain& toolchain, const std::vector<std::string>& exercises,
                             const fs::path& out, grader::Isolation isolation)
{
    for (grader::SimLanguage language : {grader::SimLanguage::cpp, grader::SimLanguage::c})
        if (auto const missing = grader::sim_missing(language)) {
            fmt::print(stderr, "grader: no similarity report: {}\n", *missing);
            fs::remove(out / "similarity.html");  // an earlier run's: not this class's
            return "not compared: " + *missing;
        }
    if (auto const problem = grader::pages_folder_problem(out)) {
        fmt::print(stderr, "grader: no similarity report: {}\n", *problem);
        return "not written: " + *problem;
    }
    std::vector<grader::StudentFolder> submissions;
    for (grader::StudentOutcome const& s : result.students)
        if (!s.taken.files.empty())
            submissions.push_back({s.source.student, out / "students" / s.source.student / "submission"});
    grader::ClassSimilarity const similarity =
        similarity_of_class(submissions, rubric, toolchain, exercises, out, isolation, true);
    std::string const outcome = grader::similarity_outcome(similarity);
    fmt::print("Similar submissions ({:.1f} s): {}: {}\n", similarity.seconds, outcome, (out / "similarity.html").string());
    return outcome;
}

}  // namespace

int batch(const BatchArguments& args)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    grader::Rubric const rubric = load_rubric_or_default(toolchain, args.rubric);
    check_exercise_names(rubric, args.exercises);
    if (!fs::is_directory(args.class_folder))
        throw UsageError(args.class_folder + ": not a folder");
    grader::Isolation isolation;
    try {
        isolation = grader::choose_isolation(args.sandbox);
        if (isolation != grader::Isolation::none && geteuid() == 0)  // each grading's users reach their folders
            grader::check_reachable_by_others({fs::temp_directory_path() / "grader-work"}, "a grading's work folder, such as",
                                              ", or run the batch with TMPDIR in a folder every user may pass "
                                              "through, such as /tmp");
    } catch (std::runtime_error const& e) {
        throw UsageError(e.what());
    }

    grader::BatchOptions options;
    options.class_folder = fs::absolute(args.class_folder);
    options.out = fs::absolute(args.out);
    options.grader_program = fs::read_symlink("/proc/self/exe");
    options.toolchain_file = fs::absolute(toolchain_path());
    options.exercises = args.exercises;
    options.jobs = args.jobs;
    options.sandbox = args.sandbox;
    options.seconds_per_submission = args.timeout;
    options.regrade = args.regrade;
    options.no_build_cache = args.no_cache;
    if (!args.cache.empty() && !args.no_cache)
        options.build_cache = fs::absolute(args.cache);
    else if (!args.no_cache && isolation != grader::Isolation::none)  // unconfined, each grading keeps its own
        options.build_cache = options.out / ".build-cache";
    options.build_cache_mb = args.cache_mb;
    if (!options.build_cache.empty())
        check_build_cache(options.build_cache, isolation);
    options.seed_per_student = args.seeds == "student" || (args.seeds == "auto" && can_draw_inputs(toolchain));
    if (options.seed_per_student && !can_draw_inputs(toolchain))
        throw UsageError("--seeds student: this grader has no reference programs (a student kit); use --seeds none");
    if (options.out == options.class_folder || options.out.string().rfind(options.class_folder.string() + "/", 0) == 0)
        throw UsageError("--out " + args.out + ": must not be inside the class folder (it would be graded too)");
    if (isolation != grader::Isolation::bubblewrap)
        fmt::print(stderr, "grader: the submissions are confined by {}\n", grader::describe(isolation));

    if (!args.shard.empty())
        std::tie(options.shard, options.shards) = parse_shard(args.shard);

    grader::BatchResult const result = grader::grade_class(rubric, options);
    grader::write_class_summary(result, rubric, options.out);
    print_batch_outcome(result, options.out);
    if (!result.reference_servers.empty())
        fmt::print("{}\n", result.reference_servers);
    grader::ClassPages pages;
    pages.speed_charts = grader::write_class_speed_page(options.out, {}, false);
    if (pages.speed_charts)
        fmt::print("Speed against accuracy: {} ({} speed test{})\n", (options.out / "speed.html").string(),
                   pages.speed_charts, pages.speed_charts == 1 ? "" : "s");
    if (args.similarity && options.shards == 1)
        pages.similarity = batch_similarity(result, rubric, toolchain, options.exercises, options.out, isolation);
    grader::write_class_report(result, rubric, options.out, pages);
    if (options.shards > 1)
        fmt::print("Shard {}: put the shards together with `grader merge SHARD_OUT... --out DIR` (which also writes the "
                   "similarity report)\n", result.shard);
    return any_not_graded(result) ? internal_error : graded;
}

int class_chart(const std::string& graded, const std::string& page, bool anonymous)
{
    if (!fs::is_regular_file(fs::path(graded) / "summary.json"))
        throw UsageError(graded + ": no summary.json (give the --out folder of a `grader batch`)");
    fs::path const written = page.empty() ? fs::path(graded) / "speed.html" : fs::path(page);
    int const charts = grader::write_class_speed_page(graded, written, anonymous);
    fmt::print("{} speed test{} charted{}: {}\n", charts, charts == 1 ? "" : "s", anonymous ? ", pseudonymously" : "",
               written.string());
    return ExitCode::graded;
}

int merge(const std::vector<std::string>& shards, const std::string& out, const std::string& rubric_path)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    std::vector<fs::path> folders;
    for (std::string const& shard : shards) {
        if (!fs::is_directory(shard))
            throw UsageError(shard + ": not a folder");
        if (fs::exists(out) && fs::equivalent(shard, out))
            throw UsageError("--out " + out + ": is one of the shards");
        folders.push_back(shard);
    }
    grader::Rubric const rubric = load_rubric_or_default(toolchain, rubric_path);
    fs::create_directories(out);
    grader::BatchResult result;
    try {
        result = grader::merge_shards(folders, out);
    } catch (grader::MergeError const& e) {
        throw UsageError(e.what());
    } catch (grader::JsonShapeError const& e) {  // a shard's summary.json that no batch wrote
        throw UsageError(e.what());
    }
    grader::write_class_summary(result, rubric, out);
    fmt::print("merged {} shard{}\n", folders.size(), folders.size() == 1 ? "" : "s");
    print_batch_outcome(result, out);
    grader::Isolation isolation = grader::Isolation::none;
    try {
        isolation = grader::choose_isolation("auto");
    } catch (std::runtime_error const&) {
    }
    grader::ClassPages pages;
    pages.speed_charts = grader::write_class_speed_page(out, {}, false);
    pages.similarity = batch_similarity(result, rubric, toolchain, {}, out, isolation);
    grader::write_class_report(result, rubric, out, pages);
    return any_not_graded(result) ? internal_error : graded;
}

}  // namespace grader::cli
