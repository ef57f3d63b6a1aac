// grader references, grader chart, grader list: the harness's own material.
#include "commands.hpp"
#include "did_you_mean.hpp"

#include "charts/failing_methods.hpp"
#include "charts/families.hpp"
#include "files/temporary_folder.hpp"
#include "charts/write_charts.hpp"
#include "process/process.hpp"
#include "references/make_references.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <map>

namespace grader::cli {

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

int chart(const ChartArguments& args)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    fs::path const source = args.source.empty() ? toolchain.repository / "exercises" : fs::path(args.source);
    if (!fs::is_directory(source))
        throw UsageError("--source " + source.string() + ": not a folder");
    std::vector<std::string> families;
    for (grader::ChartFamily const& family : grader::chart_families())
        families.push_back(family.name);
    for (std::string const& name : args.families)
        if (std::find(families.begin(), families.end(), name) == families.end())
            throw UsageError("--family " + name + ": unknown" + did_you_mean(name, families) + "; the families are " +
                             listed(families));
    std::vector<std::string> charted;
    for (grader::ChartFamily const& family : grader::chart_families())
        if (args.families.empty() || std::find(args.families.begin(), args.families.end(), family.name) != args.families.end())
            for (std::string const& e : family.exercises())
                if (std::find(charted.begin(), charted.end(), e) == charted.end())
                    charted.push_back(e);
    std::map<std::string, std::string> const failing = grader::failing_exercises(toolchain, source, charted);
    grader::TemporaryFolder const work("grader-charts");
    grader::Measurer measurer(toolchain, source, work.path());
    std::vector<grader::Chart> charts;
    for (grader::ChartFamily const& family : grader::chart_families()) {
        if (!args.families.empty() && std::find(args.families.begin(), args.families.end(), family.name) == args.families.end())
            continue;
        auto const start = grader::Clock::now();
        std::vector<grader::Chart> made = family.charts(measurer);
        for (grader::Chart& c : made)
            grader::mark_what_fails(c, failing);
        fmt::print("{:<14} {} chart{} in {:.1f} s\n", family.name, made.size(), made.size() == 1 ? "" : "s",
                   grader::seconds_since(start));
        for (grader::Chart const& c : made)
            for (std::string const& note : c.notes)
                fmt::print("  note: {}: {}\n", c.id, note);
        charts.insert(charts.end(), made.begin(), made.end());
    }
    grader::ChartFiles const files = grader::write_charts(charts, args.out, source.string());
    if (!files.gnuplot_problem.empty())
        fmt::print(stderr, "grader: {}\n", files.gnuplot_problem);
    fmt::print("Charts: {}\n", (fs::path(args.out) / "index.html").string());
    return files.gnuplot_problem.empty() ? graded : internal_error;
}

int list(const std::string& rubric_path)
{
    grader::Toolchain const toolchain = grader::load_toolchain(toolchain_path());
    grader::Rubric const rubric = load_rubric_or_default(toolchain, rubric_path);
    for (grader::RubricExercise const& e : rubric.exercises) {
        fmt::print("{} ({:g} points, {:g} s per test, {} MiB)\n", e.name, e.max_score(), e.limits.time_s, e.limits.memory_mb);
        for (grader::RubricTest const& t : e.tests)
            fmt::print("  {:<24} {:>3g}  {}{}\n", t.name, t.points, t.description,
                       t.visibility == grader::Visibility::visible ? "" : fmt::format(" [{}]", to_string(t.visibility)));
    }
    fmt::print("total {:g} points\n", rubric.max_score());
    return graded;
}

}  // namespace grader::cli
