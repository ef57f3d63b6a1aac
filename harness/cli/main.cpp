// The grader command: its subcommands' options (CLI11), and the call to each (commands.hpp).
// See `grader --help`.
#include "catalog/catalog.hpp"
#include "commands.hpp"
#include "did_you_mean.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <unistd.h>

using namespace grader::cli;

namespace {

std::string const exit_status = "Exit status: 0 when grading ran (whatever the score), 2 for a usage or rubric error,\n"
                                "1 when the grader itself failed (in batch: for some submission).";

// A subcommand's --help ends with its own examples.
std::string examples(const std::string& lines) { return "\nExamples:\n" + lines + "\n" + exit_status; }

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
               "  grader similarity graded/             submissions that share code (batch writes it too)\n"
               "  grader gradescope-package             autograder.zip, to upload to Gradescope\n"
               "  grader release ../kit                 the students' starter kit (no solutions, no hidden tests)\n"
               "  grader references                     re-render reference_images/ from solutions/\n"
               "  grader view phong                     your renders, the reference and the difference, in a window\n"
               "Each command's --help has its own examples.\n\n" +
               exit_status + " Reports: docs/report-formats.md.");

    GradeArguments args;
    CLI::App* grade_command = app.add_subcommand("grade", "grade a folder of sources laid out like exercises/");
    grade_command->footer(examples(
        "  grader grade                                  exercises/, every exercise\n"
        "  grader grade --exercise bresenham -v          one exercise, passed tests shown too\n"
        "  grader grade --summary                        a line per exercise\n"
        "  grader grade --source DIR --sandbox auto      a folder you do not trust, confined\n"
        "  grader grade --submission alice.zip --seed alice\n"
        "                                                an archive, with the cases drawn for alice\n"
        "  grader grade --source DIR --gradescope results.json --classroom grading.json\n"
        "Reports: report.json (docs/report-formats.md) and images/ in --out."));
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
                              "confine the submission's compiler and programs: bubblewrap (or on) shows them the "
                              "system, the harness's public files and their own, no network; users (as root, where "
                              "bubblewrap cannot run) gives each process a user of its own; auto: the strongest "
                              "that works here; off: process limits only. README, \"Isolation\"")
        ->check(CLI::IsMember({"auto", "on", "bubblewrap", "users", "off"}))
        ->capture_default_str();
    grade_command->add_option("--seed", args.seed,
                              "draw the seeded tests' extra cases from this text (a student's name or id), and run "
                              "the reference on them; default: the public cases");
    grade_command->add_option("--reuse", args.reuse,
                              "an earlier report.json of this submission: each exercise "
                              "whose files, part of the rubric, seed and grader did not change keeps its results and "
                              "images, nothing run; the others are graded");
    grade_command->add_option("--cache", args.cache,
                              "share the compiled objects and test programs through this folder (with other gradings: "
                              "a file compiled once; needs a sandbox; default: a folder of this grading's own)");
    grade_command->add_option("--cache-mb", args.cache_mb, "the build cache's bound, in MiB")
        ->check(CLI::Range(1, 1 << 20))
        ->capture_default_str();
    grade_command->add_flag("--no-cache", args.no_cache, "compile every file, keep nothing");
    grade_command->add_option("--hide", args.hidden, "also hide this folder or file from the sandbox (repeat)");
    grade_command->add_option("--timed-lock", args.timed_lock,
                              "take this file's lock for the timed tests (graders side by side time one at a time)");
    grade_command->add_option("--program-lock", args.program_lock,
                              "share this file's lock with the graders beside it: a dependent exercise's test program "
                              "runs alone (grader batch gives it)");
    CLI::Option* verbose = grade_command->add_flag(
        "-v,--verbose", args.verbose, "show passed tests too, and every line of every message (by default about a "
                                      "screen per exercise that lost points)");
    grade_command->add_flag("--summary", args.summary, "one line per exercise, and the total")->excludes(verbose);
    grade_command->add_option("--reference-servers", args.reference_servers,
                              "fork the references' runs from the servers in this folder (grader batch gives it)")
        ->group("");
    grade_command->add_option("--turn-waits", args.turn_waits,
                              "write here the seconds spent waiting for turns (grader batch gives it)")
        ->group("");
    grade_command->add_flag("--none-handed-in-is-graded", args.none_handed_in_is_graded,
                            "a folder with none of the files is graded (0), not a usage error (grader batch gives it)")
        ->group("");  // not shown: grader batch's
    grade_command->add_option("--harness-key", args.harness_key,
                              "the harness's key, as grader batch read it once for the class (its files are not read again)")
        ->group("");
    grade_command->add_flag("--sandbox-tried", args.sandbox_tried,
                            "bubblewrap was seen to work here (grader batch gives it): not tried again")
        ->group("");

    BatchArguments batch_args;
    CLI::App* batch_command = app.add_subcommand(
        "batch", "grade a class: each subfolder, .zip or .tar.gz of a folder is one submission");
    batch_command->footer(examples(
        "  grader batch class/ --out graded/                 every folder, .zip and .tar.gz of class/\n"
        "  grader batch class/ --out graded/ --exercise phong   one exercise for the whole class\n"
        "  grader batch class/ --out graded/ --regrade       grade again what has not changed\n"
        "  grader batch class/ --out s1/ --shard 1/4         part 1 of 4, then grader merge s1/ ... --out graded/\n"
        "Writes graded/summary.csv, summary.json, index.html and students/NAME/. Ends with the problems\n"
        "(not graded, unreadable archive, does not compile, timed out, crashed, files missing or skipped)\n"
        "and whom they concern; exits 1 when a submission could not be graded at all."));
    batch_command->add_option("class", batch_args.class_folder, "the folder of submissions")->required();
    batch_command->add_option("--out", batch_args.out, "where the reports, summaries and class report go")->required();
    batch_command->add_option("--jobs", batch_args.jobs, "submissions graded at once (default: one per core)")
        ->check(CLI::Range(0, 256));
    batch_command->add_option("--exercise", batch_args.exercises, "grade only this exercise (repeat for several)");
    batch_command->add_option("--rubric", batch_args.rubric, "the rubric (default: the repository's grader.json)");
    batch_command->add_option("--sandbox", batch_args.sandbox, "confine each submission (see grade --help)")
        ->check(CLI::IsMember({"auto", "on", "bubblewrap", "users", "off"}))
        ->capture_default_str();
    batch_command->add_option("--timeout", batch_args.timeout,
                              "seconds one submission may take in all, besides its waits for other students' turns")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    batch_command->add_option("--seeds", batch_args.seeds,
                              "the seeded tests' extra cases: drawn for each student from their name, or none (the "
                              "public cases for all); auto: per student where the reference programs are (not in a kit)")
        ->check(CLI::IsMember({"auto", "student", "none"}))
        ->capture_default_str();
    batch_command->add_flag("--regrade", batch_args.regrade, "grade again what has not changed since the last run");
    batch_command->add_option("--cache", batch_args.cache,
                              "where the class's compiled objects and test programs are shared, a file compiled "
                              "once for the class (default: OUT/.build-cache, kept for the next run; with --sandbox off, none: "
                              "each grading keeps its own)");
    batch_command->add_option("--cache-mb", batch_args.cache_mb, "the build cache's bound, in MiB")
        ->check(CLI::Range(1, 1 << 20))
        ->capture_default_str();
    batch_command->add_flag("--no-cache", batch_args.no_cache, "compile every file of every submission, keep nothing");
    batch_command->add_flag("!--no-similarity", batch_args.similarity,
                            "do not write the similarity report (similarity.html: pairs of submissions that share code)");
    batch_command->add_option("--shard", batch_args.shard,
                              "grade only part i of N of the class (every N-th submission in name order), for a class "
                              "shared between machines; then grader merge");

    std::vector<std::string> merge_shards;
    std::string merge_out, merge_rubric;
    CLI::App* merge_command = app.add_subcommand(
        "merge", "put the outputs of `grader batch --shard i/N` together: one summary and one class report");
    merge_command->footer(examples("  grader merge s1/ s2/ s3/ s4/ --out graded/       the four shards of one class"));
    merge_command->add_option("shards", merge_shards, "each shard's --out folder")->required();
    merge_command->add_option("--out", merge_out, "where the merged class goes")->required();
    merge_command->add_option("--rubric", merge_rubric, "the rubric (default: the repository's grader.json)");

    std::string class_chart_folder, class_chart_page;
    bool class_chart_anonymous = false;
    CLI::App* class_chart_command = app.add_subcommand(
        "class-chart", "the class's speed against accuracy: each student a point, for every speed test (from summary.json)");
    class_chart_command->footer(examples(
        "  grader class-chart graded/                    graded/speed.html again (grader batch writes it)\n"
        "  grader class-chart graded/ --anonymous --out show.html   pseudonyms, no links: to show the class"));
    class_chart_command->add_option("graded", class_chart_folder, "a batch's --out folder (its summary.json)")->required();
    class_chart_command->add_option("--out", class_chart_page, "the page to write (default: GRADED/speed.html)");
    class_chart_command->add_flag("--anonymous", class_chart_anonymous,
                                  "students numbered in an order drawn anew, no names and no links");

    SimilarityArguments similarity_args;
    CLI::App* similarity_command = app.add_subcommand(
        "similarity", "find submissions that share code: pairs ranked, and those close to the reference solution");
    similarity_command->footer(examples(
        "  grader similarity graded/                     a batch's --out: writes graded/similarity.html\n"
        "  grader similarity class/ --out report/        a class folder (folders, .zip, .tar.gz), not graded\n"
        "  grader similarity graded/ --above 0.4 --exercise scanline\n"
        "Compares each exercise's files with Debian's similarity-tester (sim_c++, sim_c for GLSL), leaving\n"
        "out the starter code of exercises/. Writes similarity.html, similarity/ (pairs side by side),\n"
        "similarity.csv and similarity.json. similarity/ shows the reference solution: do not publish it."));
    similarity_command->add_option("folder", similarity_args.folder, "a batch's --out folder, or a class folder")->required();
    similarity_command->add_option("--out", similarity_args.out,
                                   "where the report goes (default: the batch's folder; for a class folder, grader-similarity/)");
    similarity_command->add_option("--exercise", similarity_args.exercises, "only this exercise (repeat for several)");
    similarity_command->add_option("--rubric", similarity_args.rubric, "the rubric (default: the repository's grader.json)");
    similarity_command->add_option("--above", similarity_args.above,
                                   "flag pairs sharing at least this fraction of their own code (default: grader.json's "
                                   "similarity.report_above, else 0.6)")
        ->check(CLI::Range(0.0, 1.0));
    similarity_command->add_option("--sandbox", similarity_args.sandbox, "confine the similarity tester as the compiler is")
        ->check(CLI::IsMember({"auto", "on", "bubblewrap", "users", "off"}))
        ->capture_default_str();

    std::string package_out = "autograder.zip", package_rubric;
    CLI::App* package_command = app.add_subcommand(
        "gradescope-package", "write Gradescope's autograder zip: setup.sh, run_autograder and the grader");
    package_command->footer(examples("  grader gradescope-package                     autograder.zip, to upload to Gradescope\n"
                                       "  grader gradescope-package --rubric exam.json --out exam.zip"));
    package_command->add_option("--out", package_out, "the zip to write")->capture_default_str();
    package_command->add_option("--rubric", package_rubric, "the rubric it grades with (default: grader.json)");

    std::string release_kit, release_rubric;
    CLI::App* release_command = app.add_subcommand(
        "release", "write the student starter kit: exercises, harness, public tests and references, no solutions");
    release_command->footer(examples("  grader release ../kit                         then: cd ../kit && ./setup.sh && build/grader grade"));
    release_command->add_option("kit", release_kit, "the folder to write (new, or empty)")->required();
    release_command->add_option("--rubric", release_rubric, "the rubric whose public tests it has (default: grader.json)");

    std::string references_out;
    std::vector<std::string> references_exercises;
    CLI::App* references_command =
        app.add_subcommand("references", "render the reference images from solutions/ (default: into reference_images/)");
    references_command->footer(examples("  grader references                             every render test's image, into reference_images/\n"
                                          "  grader references --exercise phong --out /tmp/phong   one exercise's, elsewhere"));
    references_command->add_option("--out", references_out, "write them here instead");
    references_command->add_option("--exercise", references_exercises, "only this exercise (repeat for several)");

    CLI::App* view_command =
        app.add_subcommand("view", "the render tests in a window: yours, the reference, the difference (grader view --help)");
    view_command->prefix_command();
    view_command->set_help_flag();  // --help goes to the viewer

    ChartArguments chart_args;
    CLI::App* chart_command =
        app.add_subcommand("chart", "measure speed against accuracy for each method family, and chart it");
    chart_command->footer(examples("  grader chart                                  every family, your exercises/ beside the reference\n"
                                     "  grader chart --family shading --source DIR    one family, another folder"));
    chart_command->add_option("--source", chart_args.source, "the folder measured beside the reference (default: exercises/)");
    chart_command->add_option("--out", chart_args.out, "where to write the charts and index.html")->capture_default_str();
    chart_command->add_option("--family", chart_args.families, "only this family (repeat for several)");

    std::string list_rubric;
    CLI::App* list_command = app.add_subcommand("list", "list the exercises and tests of the rubric, with points");
    list_command->footer(examples("  grader list                                   grader.json's exercises, tests and points\n"
                                    "  grader list --rubric exam.json"));
    list_command->add_option("--rubric", list_rubric, "the rubric (default: the repository's grader.json)");

    if (argc > 1 && argv[1][0] != '-') {  // a subcommand's name: one the grader has?
        std::vector<std::string> names;
        for (CLI::App const* command : app.get_subcommands([](const CLI::App*) { return true; }))
            names.push_back(command->get_name());
        if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
            fmt::print(stderr, "grader: {}: not a command{}; the commands are {} (grader --help)\n", argv[1],
                       did_you_mean(argv[1], names), listed(names));
            return usage_error;
        }
    }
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
        if (*similarity_command)
            return similarity(similarity_args);
        if (*class_chart_command)
            return class_chart(class_chart_folder, class_chart_page, class_chart_anonymous);
        if (*package_command)
            return gradescope_package(package_out, package_rubric);
        if (*release_command)
            return release(release_kit, release_rubric);
        if (*references_command)
            return references(references_out, references_exercises);
        if (*chart_command)
            return chart(chart_args);
        if (*view_command) {
            std::vector<std::string> rendering;
            for (grader::ExerciseSpec const& spec : grader::catalog())
                if (spec.has_render_tests())
                    rendering.push_back(spec.name);
            std::vector<std::string> arguments = view_command->remaining();
            arguments.insert(arguments.begin(), {"--exercises-that-render", listed(rendering), "--grader",
                                                 fs::read_symlink("/proc/self/exe").string()});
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
