// The grader command: grader grade | grader list. See `grader --help`.
#include "batch/class_report_html.hpp"
#include "batch/class_summary.hpp"
#include "batch/grade_class.hpp"
#include "batch/merge_shards.hpp"
#include "batch/submissions.hpp"
#include "batch/unpack_archive.hpp"
#include "grade/grade_submission.hpp"
#include "lms/gradescope_package.hpp"
#include "lms/release_kit.hpp"
#include "process/process.hpp"
#include "charts/families.hpp"
#include "charts/write_charts.hpp"
#include "references/make_references.hpp"
#include "report/reports.hpp"
#include "rubric/rubric.hpp"
#include "run/sandbox.hpp"
#include "toolchain/toolchain.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>

#include <unistd.h>

#ifndef GRADER_TOOLCHAIN_FILE
#error "GRADER_TOOLCHAIN_FILE must name the build's toolchain.json"
#endif

namespace {

namespace fs = std::filesystem;

enum ExitCode { graded = 0, internal_error = 1, usage_error = 2 };

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

void write_json(const fs::path& path, const nlohmann::ordered_json& j)
{
    if (path.has_parent_path())
        fs::create_directories(path.parent_path());
    std::ofstream out(path);
    out << j.dump(2) << "\n";
    if (!out)
        throw std::runtime_error("cannot write " + path.string());
}

fs::path toolchain_path()
{
    char const* override_path = std::getenv("GRADER_TOOLCHAIN");
    return override_path && *override_path ? fs::path(override_path) : fs::path(GRADER_TOOLCHAIN_FILE);
}

// A folder under /tmp, removed with its contents when this goes.
struct TemporaryFolder {
    fs::path path;
    void make(std::string pattern)
    {
        if (!mkdtemp(pattern.data()))
            throw std::runtime_error("cannot create a temporary folder " + pattern);
        path = pattern;
    }
    ~TemporaryFolder()
    {
        std::error_code ignored;
        if (!path.empty())
            fs::remove_all(path, ignored);
    }
};

struct GradeArguments {
    std::string source, submission, rubric, out = "grader-report", json_path = "<OUT>/report.json", gradescope, classroom,
        keep_work,
        color = "auto", sandbox = "off";
    std::vector<std::string> exercises, hidden;
    std::string timed_lock, seed;
    int jobs = 0;
    bool verbose = false;
};

// Whether this build can draw inputs from a seed: the reference programs are there (not in a kit).
bool can_draw_inputs(const grader::Toolchain& toolchain)
{
    return std::all_of(toolchain.exercises.begin(), toolchain.exercises.end(),
                       [](auto const& e) { return !e.second.reference_program.empty(); });
}

int grade(const GradeArguments& args)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    grader::Rubric const rubric =
        grader::load_rubric(args.rubric.empty() ? toolchain.repository / "grader.json" : fs::path(args.rubric));
    for (std::string const& name : args.exercises)
        if (!rubric.find(name)) {
            std::string names;
            for (auto const& e : rubric.exercises)
                names += (names.empty() ? "" : ", ") + e.name;
            throw UsageError("--exercise " + name + ": not in " + rubric.path.string() + " (it has " + names + ")");
        }
    fs::path source = args.source.empty() ? toolchain.repository / "exercises" : fs::path(args.source);
    if (!fs::is_directory(source))
        throw UsageError("--source " + source.string() + ": not a folder");
    std::vector<std::string> notes;
    TemporaryFolder taken_folder;
    if (!args.submission.empty()) {
        if (!args.source.empty())
            throw UsageError("--source and --submission: give one (--submission takes a loose folder or an archive)");
        fs::path const path = args.submission;
        bool const archive = fs::is_regular_file(path) && grader::is_archive_name(path);
        if (!fs::is_directory(path) && !archive)
            throw UsageError("--submission " + path.string() + ": neither a folder nor an archive (.zip, .tar.gz)");
        grader::SubmissionSource const submission{path.filename().string(), path, archive};
        // taken into the report's folder, where the instructor can see what was graded
        taken_folder.make("/tmp/grader-taken-XXXXXX");
        source = args.out.empty() ? taken_folder.path / "submission" : fs::absolute(args.out) / "submission";
        notes = grader::describe_taken(submission, grader::take_submission(submission, taken_folder.path / "unpacked", source));
    }

    grader::GradeOptions options;
    options.source_dir = source;
    options.exercises = args.exercises;
    options.jobs = args.jobs;
    options.keep_work_dir = args.keep_work.empty() ? fs::path() : fs::absolute(args.keep_work);
    options.also_hidden.assign(args.hidden.begin(), args.hidden.end());
    options.timed_lock = args.timed_lock;
    options.seed = args.seed;
    if (!args.seed.empty() && !can_draw_inputs(toolchain))
        throw UsageError("--seed: this grader has no reference programs (a student kit): the drawn cases are the "
                         "public ones, seed 0");
    options.sandbox = args.sandbox == "on" || (args.sandbox == "auto" && grader::Sandbox::detect().available);
    grader::Report report = grader::grade_submission(toolchain, rubric, options);
    report.source = args.submission.empty() ? source.string() : args.submission;
    report.notes = notes;
    if (!args.out.empty())
        grader::write_render_images(report, grader::PngFiles(toolchain.png_module), fs::path(args.out) / "images");

    grader::TerminalStyle style;
    style.color = args.color == "always" || (args.color == "auto" && isatty(STDOUT_FILENO) && !std::getenv("NO_COLOR"));
    style.verbose = args.verbose;
    fmt::print("Graded {} against {}\n", report.source, rubric.path.string());
    for (std::string const& note : notes)
        fmt::print("{}\n", note);
    if (options.sandbox || args.verbose)
        fmt::print("Isolation: {}\n", report.isolation);
    grader::print_terminal_report(stdout, report, style);

    std::string const json_path =
        args.json_path == "<OUT>/report.json" ? (args.out.empty() ? "" : (fs::path(args.out) / "report.json").string())
                                              : args.json_path;
    if (!json_path.empty()) {
        write_json(json_path, grader::json_report(report));
        fmt::print("Report: {}\n", json_path);
    }
    if (!args.gradescope.empty()) {
        write_json(args.gradescope, grader::gradescope_report(report));
        fmt::print("Gradescope results: {}\n", args.gradescope);
    }
    if (!args.classroom.empty()) {
        write_json(args.classroom, grader::classroom_report(report));
        fmt::print("GitHub Classroom results: {}\n", args.classroom);
    }
    return graded;
}

struct BatchArguments {
    std::string class_folder, out, rubric, sandbox = "auto", seeds = "auto";
    std::vector<std::string> exercises;
    int jobs = 0;
    std::string shard;
    double timeout = 900;
    bool regrade = false;
};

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
    std::size_t failed = 0, unchanged = 0, changes = 0;
    for (grader::StudentOutcome const& s : result.students) {
        failed += s.failed;
        unchanged += s.state == "unchanged";
        changes += s.changes.size();
    }
    for (std::string const& name : result.ignored)
        fmt::print("not a submission (neither a folder nor an archive): {}\n", name);
    fmt::print("{} submissions: {} graded, {} unchanged since the last run, {} not graded\n", result.students.size(),
               result.students.size() - unchanged - failed, unchanged, failed);
    if (changes)
        fmt::print("{} test scores moved since the last run: {}\n", changes, (out / "changes.txt").string());
    fmt::print("Class report: {}\nTables: {} and summary.json\n", (out / "index.html").string(),
               (out / "summary.csv").string());
}

bool any_failed(const grader::BatchResult& result)
{
    return std::any_of(result.students.begin(), result.students.end(), [](auto const& s) { return s.failed; });
}

int batch(const BatchArguments& args)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    grader::Rubric const rubric =
        grader::load_rubric(args.rubric.empty() ? toolchain.repository / "grader.json" : fs::path(args.rubric));
    for (std::string const& name : args.exercises)
        if (!rubric.find(name))
            throw UsageError("--exercise " + name + ": not in " + rubric.path.string());
    if (!fs::is_directory(args.class_folder))
        throw UsageError(args.class_folder + ": not a folder");
    if (args.sandbox == "on" && !grader::Sandbox::detect().available)
        throw UsageError("--sandbox on: " + grader::Sandbox::detect().unavailable_because);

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
    options.seed_per_student = args.seeds == "student" || (args.seeds == "auto" && can_draw_inputs(toolchain));
    if (options.seed_per_student && !can_draw_inputs(toolchain))
        throw UsageError("--seeds student: this grader has no reference programs (a student kit); use --seeds none");
    if (options.out == options.class_folder || options.out.string().rfind(options.class_folder.string() + "/", 0) == 0)
        throw UsageError("--out " + args.out + ": must not be inside the class folder (it would be graded too)");
    if (args.sandbox == "auto" && !grader::Sandbox::detect().available)
        fmt::print(stderr, "grader: no sandbox ({}): the submissions run with process limits only\n",
                   grader::Sandbox::detect().unavailable_because);

    if (!args.shard.empty())
        std::tie(options.shard, options.shards) = parse_shard(args.shard);

    grader::BatchResult const result = grader::grade_class(rubric, options);
    grader::write_class_summary(result, rubric, options.out);
    grader::write_class_report(result, rubric, options.out);
    print_batch_outcome(result, options.out);
    if (options.shards > 1)
        fmt::print("Shard {}: put the shards together with `grader merge SHARD_OUT... --out DIR`\n", result.shard);
    return any_failed(result) ? internal_error : graded;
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
    grader::Rubric const rubric =
        grader::load_rubric(rubric_path.empty() ? toolchain.repository / "grader.json" : fs::path(rubric_path));
    fs::create_directories(out);
    grader::BatchResult result;
    try {
        result = grader::merge_shards(folders, out);
    } catch (grader::MergeError const& e) {
        throw UsageError(e.what());
    }
    grader::write_class_summary(result, rubric, out);
    grader::write_class_report(result, rubric, out);
    fmt::print("merged {} shard{}\n", folders.size(), folders.size() == 1 ? "" : "s");
    print_batch_outcome(result, out);
    return any_failed(result) ? internal_error : graded;
}

int gradescope_package(const std::string& out, const std::string& rubric_path)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    fs::path const rubric_file = rubric_path.empty() ? toolchain.repository / "grader.json" : fs::path(rubric_path);
    grader::Rubric const rubric = grader::load_rubric(rubric_file);  // a broken rubric is refused here, not on Gradescope
    grader::PackageContents const made = grader::write_gradescope_package(toolchain.repository, rubric_file, out);
    fmt::print("Wrote {}: {} files, {:.1f} MiB unpacked, {} exercises, {:g} points\n", out, made.files,
               made.bytes / 1048576.0, rubric.exercises.size(), rubric.max_score());
    fmt::print("On Gradescope: a Programming Assignment, Autograder: Zip file upload, base image Ubuntu 22.04;\n"
               "building the image takes a few minutes (packages, then the grader). Students hand in their\n"
               "files, a .zip of their project folder, or their repository.\n");
    return graded;
}

int release(const std::string& kit, const std::string& rubric_path)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    fs::path const rubric_file = rubric_path.empty() ? toolchain.repository / "grader.json" : fs::path(rubric_path);
    grader::Rubric const rubric = grader::load_rubric(rubric_file);
    grader::ReleasedKit made;
    try {
        made = grader::write_release_kit(toolchain, rubric_file, kit);
    } catch (grader::ReleaseError const& e) {
        throw UsageError(e.what());
    }
    fmt::print("Wrote the starter kit {}: {} files, no solutions\n", kit, made.files);
    if (made.hidden_tests.empty())
        fmt::print("Hidden tests left out: none (mark a test \"visibility\": \"hidden\" in the rubric to keep it out)\n");
    else
        fmt::print("Hidden tests left out ({}): {}\n", made.hidden_tests.size(), fmt::join(made.hidden_tests, ", "));
    fmt::print("Prebuilt from this build: {}\n", fmt::join(made.prebuilt, ", "));
    fmt::print("Check it: cd {} && ./setup.sh && build/grader grade\n", kit);
    return graded;
}

int references(const std::string& out, const std::vector<std::string>& exercises)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    fs::path const folder = out.empty() ? toolchain.repository / "reference_images" : fs::path(out);
    grader::ReferenceRun const run = grader::make_reference_images(toolchain, exercises, folder);
    int changed = 0;
    for (grader::ReferenceImage const& image : run.images) {
        fmt::print("{} {}\n", image.changed ? "wrote    " : "unchanged", image.file.string());
        changed += image.changed;
    }
    fmt::print("{} reference images rendered on {}, {} changed\n", run.images.size(), run.renderer, changed);
    return graded;
}

struct ChartArguments {
    std::string source, out = "grader-charts";
    std::vector<std::string> families;
};

int chart(const ChartArguments& args)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    fs::path const source = args.source.empty() ? toolchain.repository / "exercises" : fs::path(args.source);
    if (!fs::is_directory(source))
        throw UsageError("--source " + source.string() + ": not a folder");
    for (std::string const& name : args.families)
        if (std::none_of(grader::chart_families().begin(), grader::chart_families().end(),
                         [&](const grader::ChartFamily& f) { return f.name == name; }))
            throw UsageError("--family " + name + ": unknown");
    char pattern[] = "/tmp/grader-charts-XXXXXX";
    if (!mkdtemp(pattern))
        throw std::runtime_error("cannot create a temporary folder");
    grader::Measurer measurer(toolchain, source, pattern);
    std::vector<grader::Chart> charts;
    for (grader::ChartFamily const& family : grader::chart_families()) {
        if (!args.families.empty() && std::find(args.families.begin(), args.families.end(), family.name) == args.families.end())
            continue;
        auto const start = grader::Clock::now();
        std::vector<grader::Chart> made = family.charts(measurer);
        fmt::print("{:<14} {} chart{} in {:.1f} s\n", family.name, made.size(), made.size() == 1 ? "" : "s",
                   grader::seconds_since(start));
        for (grader::Chart const& c : made)
            for (std::string const& note : c.notes)
                fmt::print("  note: {}: {}\n", c.id, note);
        charts.insert(charts.end(), made.begin(), made.end());
    }
    fs::remove_all(pattern);
    grader::ChartFiles const files = grader::write_charts(charts, args.out, source.string());
    if (!files.gnuplot_problem.empty())
        fmt::print(stderr, "grader: {}\n", files.gnuplot_problem);
    fmt::print("Charts: {}\n", (fs::path(args.out) / "index.html").string());
    return files.gnuplot_problem.empty() ? graded : internal_error;
}

int list(const std::string& rubric_path)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    grader::Rubric const rubric =
        grader::load_rubric(rubric_path.empty() ? toolchain.repository / "grader.json" : fs::path(rubric_path));
    for (grader::RubricExercise const& e : rubric.exercises) {
        fmt::print("{} ({:g} points, {:g} s per test, {} MiB)\n", e.name, e.max_score(), e.limits.time_s, e.limits.memory_mb);
        for (grader::RubricTest const& t : e.tests)
            fmt::print("  {:<24} {:>3g}  {}{}\n", t.name, t.points, t.description,
                       t.visibility == grader::Visibility::visible ? "" : fmt::format(" [{}]", to_string(t.visibility)));
    }
    fmt::print("total {:g} points\n", rubric.max_score());
    return graded;
}

}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{"The grader of CSC-43043-EP: builds a submission's exercises, runs them in isolated processes,\n"
                 "judges what they computed against the reference solutions, and reports scores."};
    app.require_subcommand(1);
    app.footer("\nExamples:\n"
               "  grader grade                          grade exercises/ (the stubs you edit)\n"
               "  grader grade --exercise bresenham     one exercise, while you work on it\n"
               "  grader grade --source DIR --gradescope results.json\n"
               "  grader list                           what grader.json grades, with points\n"
               "  grader batch class/ --out graded/     a whole class: summary.csv, index.html\n"
               "  grader batch class/ --out s2/ --shard 2/4, then grader merge s1/ s2/ s3/ s4/ --out graded/\n"
               "  grader gradescope-package             autograder.zip, to upload to Gradescope\n"
               "  grader release ../kit                 the students' starter kit (no solutions, no hidden tests)\n"
               "  grader references                     re-render reference_images/ from solutions/\n"
               "  grader view phong                     your renders, the reference and the difference, in a window\n\n"
               "Exit status: 0 when grading ran (whatever the score), 2 for a usage or rubric error,\n"
               "1 when the grader itself failed (in batch: for some submission). Reports: docs/report-formats.md.");

    GradeArguments args;
    CLI::App* grade_command = app.add_subcommand("grade", "grade a folder of sources laid out like exercises/");
    grade_command->add_option("--source", args.source, "the folder to grade (default: the repository's exercises/)");
    grade_command->add_option("--submission", args.submission,
                              "grade a handed-in folder or archive, laid out loosely: its top folder found, shaders "
                              "beside the sources taken, as grader batch does");
    grade_command->add_option("--exercise", args.exercises, "grade only this exercise (repeat for several)");
    grade_command->add_option("--out", args.out, "the report's folder: report.json and images/ ('' for none)")
        ->capture_default_str();
    grade_command->add_option("--json", args.json_path, "where to write the JSON report ('' for none)")
        ->capture_default_str();
    grade_command->add_option("--gradescope", args.gradescope, "also write Gradescope's results.json here");
    grade_command->add_option("--classroom", args.classroom,
                              "also write the result GitHub Classroom's grading reporter reads here");
    grade_command->add_option("--rubric", args.rubric, "the rubric (default: the repository's grader.json)");
    grade_command->add_option("--jobs", args.jobs, "exercises graded at once (default: one per core)")
        ->check(CLI::Range(0, 256));
    grade_command->add_option("--keep-work", args.keep_work, "keep the build and run folders here");
    grade_command->add_option("--color", args.color, "colour the terminal report")
        ->check(CLI::IsMember({"auto", "always", "never"}))
        ->capture_default_str();
    grade_command->add_option("--sandbox", args.sandbox,
                              "confine the submission's compiler and programs with bubblewrap: no network, solutions "
                              "hidden, writes only to its scratch folder (auto: when bubblewrap works here)")
        ->check(CLI::IsMember({"auto", "on", "off"}))
        ->capture_default_str();
    grade_command->add_option("--seed", args.seed,
                              "draw the seeded tests' extra cases from this text (a student's name or id), and run "
                              "the reference on them; default: the public cases");
    grade_command->add_option("--hide", args.hidden, "also hide this folder or file from the sandbox (repeat)");
    grade_command->add_option("--timed-lock", args.timed_lock,
                              "take this file's lock for the timed tests (graders side by side time one at a time)");
    grade_command->add_flag("-v,--verbose", args.verbose, "show passed tests too");

    BatchArguments batch_args;
    CLI::App* batch_command = app.add_subcommand(
        "batch", "grade a class: each subfolder, .zip or .tar.gz of a folder is one submission");
    batch_command->add_option("class", batch_args.class_folder, "the folder of submissions")->required();
    batch_command->add_option("--out", batch_args.out, "where the reports, summaries and class report go")->required();
    batch_command->add_option("--jobs", batch_args.jobs, "submissions graded at once (default: one per core)")
        ->check(CLI::Range(0, 256));
    batch_command->add_option("--exercise", batch_args.exercises, "grade only this exercise (repeat for several)");
    batch_command->add_option("--rubric", batch_args.rubric, "the rubric (default: the repository's grader.json)");
    batch_command->add_option("--sandbox", batch_args.sandbox, "confine each submission (see grade --help)")
        ->check(CLI::IsMember({"auto", "on", "off"}))
        ->capture_default_str();
    batch_command->add_option("--timeout", batch_args.timeout, "seconds one submission may take in all")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    batch_command->add_option("--seeds", batch_args.seeds,
                              "the seeded tests' extra cases: drawn for each student from their name, or none (the "
                              "public cases for all); auto: per student where the reference programs are (not in a kit)")
        ->check(CLI::IsMember({"auto", "student", "none"}))
        ->capture_default_str();
    batch_command->add_flag("--regrade", batch_args.regrade, "grade again what has not changed since the last run");
    batch_command->add_option("--shard", batch_args.shard,
                              "grade only part i of N of the class (every N-th submission in name order), for a class "
                              "shared between machines; then grader merge");

    std::vector<std::string> merge_shards;
    std::string merge_out, merge_rubric;
    CLI::App* merge_command = app.add_subcommand(
        "merge", "put the outputs of `grader batch --shard i/N` together: one summary and one class report");
    merge_command->add_option("shards", merge_shards, "each shard's --out folder")->required();
    merge_command->add_option("--out", merge_out, "where the merged class goes")->required();
    merge_command->add_option("--rubric", merge_rubric, "the rubric (default: the repository's grader.json)");

    std::string package_out = "autograder.zip", package_rubric;
    CLI::App* package_command = app.add_subcommand(
        "gradescope-package", "write Gradescope's autograder zip: setup.sh, run_autograder and the grader");
    package_command->add_option("--out", package_out, "the zip to write")->capture_default_str();
    package_command->add_option("--rubric", package_rubric, "the rubric it grades with (default: grader.json)");

    std::string release_kit, release_rubric;
    CLI::App* release_command = app.add_subcommand(
        "release", "write the student starter kit: exercises, harness, public tests and references, no solutions");
    release_command->add_option("kit", release_kit, "the folder to write (new, or empty)")->required();
    release_command->add_option("--rubric", release_rubric, "the rubric whose public tests it has (default: grader.json)");

    std::string references_out;
    std::vector<std::string> references_exercises;
    CLI::App* references_command =
        app.add_subcommand("references", "render the reference images from solutions/ (default: into reference_images/)");
    references_command->add_option("--out", references_out, "write them here instead");
    references_command->add_option("--exercise", references_exercises, "only this exercise (repeat for several)");

    CLI::App* view_command =
        app.add_subcommand("view", "the render tests in a window: yours, the reference, the difference (grader view --help)");
    view_command->prefix_command();
    view_command->set_help_flag();  // --help goes to the viewer

    ChartArguments chart_args;
    CLI::App* chart_command =
        app.add_subcommand("chart", "measure speed against accuracy for each method family, and chart it");
    chart_command->add_option("--source", chart_args.source, "the folder measured beside the reference (default: exercises/)");
    chart_command->add_option("--out", chart_args.out, "where to write the charts and index.html")->capture_default_str();
    chart_command->add_option("--family", chart_args.families, "only this family (repeat for several)");

    std::string list_rubric;
    CLI::App* list_command = app.add_subcommand("list", "list the exercises and tests of the rubric, with points");
    list_command->add_option("--rubric", list_rubric, "the rubric (default: the repository's grader.json)");

    try {
        app.parse(argc, argv);
    } catch (CLI::ParseError const& e) {
        int const code = app.exit(e);
        return code == 0 ? 0 : usage_error;
    }

    try {
        if (*grade_command)
            return grade(args);
        if (*batch_command)
            return batch(batch_args);
        if (*merge_command)
            return merge(merge_shards, merge_out, merge_rubric);
        if (*package_command)
            return gradescope_package(package_out, package_rubric);
        if (*release_command)
            return release(release_kit, release_rubric);
        if (*references_command)
            return references(references_out, references_exercises);
        if (*chart_command)
            return chart(chart_args);
        if (*view_command) {
            std::vector<std::string> arguments = view_command->remaining();
            std::vector<char*> argv_view = {const_cast<char*>(GRADER_VIEWER)};
            for (std::string& a : arguments)
                argv_view.push_back(a.data());
            argv_view.push_back(nullptr);
            execv(GRADER_VIEWER, argv_view.data());
            throw std::runtime_error(std::string("cannot run the viewer ") + GRADER_VIEWER + ": " + std::strerror(errno));
        }
        return list(list_rubric);
    } catch (grader::RubricError const& e) {
        fmt::print(stderr, "grader: {}\n", e.what());
        return usage_error;
    } catch (UsageError const& e) {
        fmt::print(stderr, "grader: {}\n", e.what());
        return usage_error;
    } catch (std::exception const& e) {
        fmt::print(stderr, "grader: {}\n", e.what());
        return internal_error;
    }
}
