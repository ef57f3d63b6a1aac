// grader grade: one submission, for the terminal, report.json, Gradescope and GitHub Classroom.
#include "commands.hpp"
#include "did_you_mean.hpp"

#include "catalog/catalog.hpp"

#include "files/temporary_folder.hpp"

#include "batch/submissions.hpp"
#include "batch/unpack_archive.hpp"
#include "grade/grade_submission.hpp"
#include "files/strict_json.hpp"
#include "report/report_json.hpp"
#include "report/report_page.hpp"
#include "report/reports.hpp"
#include "run/sandbox.hpp"

#include <fmt/format.h>

#include <cstdlib>

#include <algorithm>
#include <optional>

#include <unistd.h>

namespace grader::cli {

namespace {

// A folder with none of the files graded is the wrong folder: one line, not a "not found" per test.
void check_holds_an_exercise_file(const fs::path& source, const grader::Rubric& rubric,
                                  const std::vector<std::string>& chosen)
{
    std::vector<std::string> files;
    for (grader::RubricExercise const& e : rubric.exercises) {
        grader::ExerciseSpec const* spec = grader::find_exercise(e.name);
        if (!spec || (!chosen.empty() && std::find(chosen.begin(), chosen.end(), e.name) == chosen.end()))
            continue;
        std::vector<std::string> const submitted = spec->submitted_files();
        files.insert(files.end(), submitted.begin(), submitted.end());
    }
    std::error_code ec;
    if (std::none_of(files.begin(), files.end(), [&](const std::string& f) { return fs::exists(source / f, ec); }))
        throw UsageError("--source " + source.string() + ": none of the files graded is there (" + listed(files) +
                         "): is it a folder laid out like exercises/?");
}

// The report's folder, which may be a submission's own (grade --source alice --out alice/report):
// not a link, and what the grader writes there does not stay from before (a report.json that a
// crash would leave standing, a copy of the submission with links in it). The files it writes
// are written through no link (files/text_files.hpp, files/clear_way.hpp).
void prepare_report_folder(const fs::path& out, bool report_inside, bool submission_inside)
{
    std::error_code ec;
    fs::file_status const status = fs::symlink_status(out, ec);
    if (fs::is_symlink(status))
        throw UsageError("--out " + out.string() + ": a link; give the folder itself");
    if (fs::exists(status) && !fs::is_directory(status))
        throw UsageError("--out " + out.string() + ": exists and is not a folder");
    fs::create_directories(out);
    if (report_inside)
        fs::remove_all(out / "report.json");  // a file, a link, or a folder left in its place
    if (submission_inside)
        fs::remove_all(out / "submission");
}

// The earlier report that --reuse names (a regular file of at most 64 MiB), its renders' images
// taken from images/ beside it, never where it says they are (a crafted report named any file:
// red team 25), and less the exercises whose images are not all there, as files reached through
// no link (they are graded again); none when it does not read, and then everything is graded.
std::optional<grader::Report> earlier_report(const fs::path& path, std::vector<std::string>& notes)
{
    std::error_code ec;
    fs::file_status const status = fs::symlink_status(path, ec);
    if (!fs::is_regular_file(status) || fs::file_size(path, ec) > (std::uintmax_t(64) << 20)) {
        notes.push_back("--reuse " + path.string() + ": " +
                        (!fs::exists(status) ? "not there" : "not a report (a regular file of at most 64 MiB)") +
                        "; every exercise is graded");
        return std::nullopt;
    }
    std::optional<grader::Report> report;
    try {
        report = grader::read_report(path);
    } catch (grader::JsonShapeError const& e) {
        notes.push_back("--reuse: " + std::string(e.what()) + "; every exercise is graded");
        return std::nullopt;
    }
    if (!report)
        return std::nullopt;
    fs::path const images = path.parent_path() / "images";
    auto const no_link = [](const fs::path& p) {
        std::error_code e;
        return !fs::is_symlink(fs::symlink_status(p, e));
    };
    std::vector<grader::ExerciseResult> takeable;
    for (grader::ExerciseResult& e : report->exercises) {
        if (!grader::find_exercise(e.name))
            continue;
        bool const has_renders = std::any_of(e.tests.begin(), e.tests.end(), [](const grader::TestResult& t) { return bool(t.render); });
        grader::point_at_images(e, images);
        if (!has_renders || (no_link(images) && no_link(images / e.name) && grader::has_its_images(e)))
            takeable.push_back(std::move(e));
    }
    report->exercises = std::move(takeable);
    return report;
}

}  // namespace

int grade(const GradeArguments& args)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    grader::Rubric const rubric = load_rubric_or_default(toolchain, args.rubric);
    check_exercise_names(rubric, args.exercises);
    fs::path source = args.source.empty() ? toolchain.repository / "exercises" : fs::path(args.source);
    if (!fs::is_directory(source))
        throw UsageError("--source " + source.string() + ": not a folder");
    if (args.submission.empty() && !args.none_handed_in_is_graded)
        check_holds_an_exercise_file(source, rubric, args.exercises);
    std::vector<std::string> notes;
    std::optional<grader::Report> const previous = args.reuse.empty() ? std::nullopt : earlier_report(args.reuse, notes);
    if (!args.out.empty())
        prepare_report_folder(args.out, args.json_path == "<OUT>/report.json", !args.submission.empty());
    std::optional<grader::TemporaryFolder> taken_folder;
    if (!args.submission.empty()) {
        if (!args.source.empty())
            throw UsageError("--source and --submission: give one (--submission takes a loose folder or an archive)");
        fs::path const path = args.submission;
        bool const archive = fs::is_regular_file(path) && grader::is_archive_name(path);
        if (!fs::is_directory(path) && !archive)
            throw UsageError("--submission " + path.string() + ": neither a folder nor an archive (.zip, .tar.gz)");
        grader::SubmissionSource const submission{path.filename().string(), path, archive};
        // taken into the report's folder, where the instructor can see what was graded
        taken_folder.emplace("grader-taken");
        source = args.out.empty() ? taken_folder->path() / "submission" : fs::absolute(args.out) / "submission";
        notes = grader::describe_taken(submission, grader::take_submission(submission, taken_folder->path() / "unpacked", source));
    }

    grader::GradeOptions options;
    options.source_dir = source;
    options.exercises = args.exercises;
    options.jobs = args.jobs;
    options.keep_work_dir = args.keep_work.empty() ? fs::path() : fs::absolute(args.keep_work);
    options.also_hidden.assign(args.hidden.begin(), args.hidden.end());
    options.timed_lock = args.timed_lock;
    options.program_lock = args.program_lock;
    options.turn_waits = args.turn_waits;
    options.reference_servers = args.reference_servers;
    options.harness_key = args.harness_key;
    options.seed = args.seed;
    options.previous = previous;
    options.build_cache = args.cache.empty() ? fs::path() : fs::absolute(args.cache);
    options.no_build_cache = args.no_cache;
    options.build_cache_bytes = std::uintmax_t(args.cache_mb) << 20;
    if (!args.seed.empty() && !can_draw_inputs(toolchain))
        throw UsageError("--seed: this grader has no reference programs (a student kit): the drawn cases are the "
                         "public ones, seed 0");
    try {
        options.isolation = grader::choose_isolation(args.sandbox, args.sandbox_tried);
    } catch (std::runtime_error const& e) {
        throw UsageError(e.what());
    }
    if (!args.cache.empty() && !args.no_cache)
        check_build_cache(options.build_cache, options.isolation);
    grader::Report report = grader::grade_submission(toolchain, rubric, options);
    report.source = args.submission.empty() ? source.string() : args.submission;
    report.notes.insert(report.notes.begin(), notes.begin(), notes.end());
    fs::path page;
    if (!args.out.empty()) {
        if (previous)  // what an exercise graded again drew before is not left beside what it draws now
            for (grader::ExerciseResult const& e : report.exercises)
                if (!e.kept)
                    fs::remove_all(fs::path(args.out) / "images" / e.name);
        grader::write_render_images(report, grader::PngFiles(toolchain.png_module), fs::path(args.out) / "images");
        fs::path folder = fs::path(report.source).lexically_normal();
        std::string const graded = (folder.has_filename() ? folder : folder.parent_path()).filename().string();
        page = grader::write_report_page(report, rubric.course.empty() ? graded : graded + " · " + rubric.course, args.out);
    }

    grader::TerminalStyle style;
    style.color = args.color == "always" || (args.color == "auto" && isatty(STDOUT_FILENO) && !std::getenv("NO_COLOR"));
    style.verbose = args.verbose;
    style.summary = args.summary;
    fmt::print("Graded {} against {}\n", grader::printable(report.source), grader::printable(rubric.path.string()));
    for (std::string const& note : report.notes)
        fmt::print("{}\n", grader::printable(note));
    if (options.isolation != grader::Isolation::none || args.verbose)
        fmt::print("Isolation: {}\n", report.isolation);
    grader::print_terminal_report(stdout, report, style);

    std::string const json_path =
        args.json_path == "<OUT>/report.json" ? (args.out.empty() ? "" : (fs::path(args.out) / "report.json").string())
                                              : args.json_path;
    if (!json_path.empty()) {
        write_json(json_path, grader::json_report(report));
        fmt::print("Report: {}\n", json_path);
    }
    if (!page.empty())
        fmt::print("Page: {}\n", grader::printable(page.string()));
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

}  // namespace grader::cli
