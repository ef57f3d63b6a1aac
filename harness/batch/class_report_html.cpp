#include "class_report_html.hpp"

#include "files/text_files.hpp"
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>

namespace grader {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr int histogram_bins = 10;

std::string escape(const std::string& text)
{
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

// The page's frame: a style of its own, and a count of the images that failed to load, which
// the page writes on its body (data-broken-images) for a test, or a reader, to see.
std::string page(const std::string& title, const std::string& body)
{
    return fmt::format(R"(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>{0}</title>
<style>
body {{ font: 14px/1.4 system-ui, sans-serif; margin: 1.5em; color: #222; }}
table {{ border-collapse: collapse; margin: 0.5em 0 1.5em; }}
th, td {{ border: 1px solid #ccc; padding: 2px 8px; text-align: right; }}
th {{ background: #f0f0f0; }} td.name, th.name {{ text-align: left; }}
.bar {{ display: inline-block; height: 10px; background: #4a8; }}
pre {{ background: #f7f7f7; padding: 6px; white-space: pre-wrap; margin: 2px 0; }}
.images img {{ width: 192px; image-rendering: pixelated; border: 1px solid #ccc; margin-right: 6px; }}
.failed {{ color: #b00; }} .passed {{ color: #080; }}
</style></head>
<body><h1>{0}</h1>
{1}
<script>
window.addEventListener('load', function () {{
  var broken = 0; for (var i of document.images) if (!i.complete || i.naturalWidth === 0) broken++;
  document.body.dataset.brokenImages = broken; document.body.dataset.images = document.images.length;
}});
</script>
</body></html>
)",
                       escape(title), body);
}

// A cell coloured from red (none) to green (all).
std::string score_cell(double score, double max_score)
{
    double const f = max_score > 0 ? std::clamp(score / max_score, 0.0, 1.0) : 0;
    return fmt::format(R"h(<td style="background: hsl({:.0f}, 70%, 85%)">{:g}</td>)h", 120 * f, score);
}

std::string histogram_svg(const std::vector<double>& fractions)
{
    std::vector<int> bins(histogram_bins, 0);
    for (double f : fractions)
        ++bins[std::min(histogram_bins - 1, int(std::clamp(f, 0.0, 1.0) * histogram_bins))];
    int const tallest = std::max(1, *std::max_element(bins.begin(), bins.end()));
    int const width = 40, height = 120;
    std::string svg = fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" role="img">)",
                                  width * histogram_bins + 20, height + 40);
    for (int b = 0; b < histogram_bins; ++b) {
        int const h = bins[b] * height / tallest;
        svg += fmt::format(R"(<rect x="{}" y="{}" width="{}" height="{}" fill="#4a8"><title>{}-{} %: {}</title></rect>)",
                           10 + b * width, 10 + height - h, width - 4, h, b * 10, b * 10 + 10, bins[b]);
        svg += fmt::format(R"(<text x="{}" y="{}" font-size="11" text-anchor="middle">{}</text>)", 10 + b * width + 18,
                           height + 24, bins[b]);
        svg += fmt::format(R"(<text x="{}" y="{}" font-size="10" text-anchor="middle" fill="#666">{}%</text>)",
                           10 + b * width + 18, height + 37, b * 10);
    }
    return svg + "</svg>";
}

std::string student_page(const StudentOutcome& s, const fs::path& folder)
{
    std::string body = R"(<p><a href="../../index.html">&larr; the class</a></p>)";
    if (s.failed) {
        body += "<p class=\"failed\">Not graded: " + escape(s.error) + "</p>";
        return page(s.source.student, body);
    }
    body += fmt::format("<p><b>{:g} / {:g}</b> &middot; {} &middot; from {}</p>", s.report.value("score", 0.0),
                        s.report.value("max_score", 0.0), escape(s.state), escape(s.source.path.filename().string()));
    body += "<p>Taken";
    if (!s.taken.root.empty())
        body += " from the folder <code>" + escape(s.taken.root) + "</code>";
    body += ": ";
    for (TakenFile const& f : s.taken.files)
        body += "<code>" + escape(f.file) + "</code>" + (f.from != f.file && f.from != s.taken.root + "/" + f.file
                                                              ? " (from <code>" + escape(f.from) + "</code>)"
                                                              : "") + " ";
    if (!s.taken.missing.empty()) {
        body += "<br><span class=\"failed\">Missing:";
        for (std::string const& m : s.taken.missing)
            body += " <code>" + escape(m) + "</code>";
        body += "</span>";
    }
    if (!s.taken.ignored.empty())
        body += fmt::format("<br>{} other file{} ignored", s.taken.ignored.size(), s.taken.ignored.size() == 1 ? "" : "s");
    if (!s.taken.problem.empty())
        body += "<br><span class=\"failed\">" + escape(s.taken.problem) + "</span>";
    body += "</p>";
    if (!s.report.value("seed", "").empty())
        body += "<p>The cases labelled <i>drawn for you</i> were drawn from <code>" + escape(s.report.value("seed", "")) +
                "</code>.</p>";
    if (!s.changes.empty()) {
        body += "<h2>Points that moved</h2><ul>";
        for (ScoreChange const& c : s.changes)
            body += "<li>" + escape(describe(c)) + "</li>";
        body += "</ul>";
    }
    for (json const& e : s.report.value("exercises", json::array())) {
        bool const full = e.value("score", 0.0) >= e.value("max_score", 0.0);
        body += fmt::format("<details{}><summary><h2 style=\"display: inline\">{} &middot; {:g} / {:g}</h2></summary>",
                            full ? "" : " open", escape(e.value("name", "")), e.value("score", 0.0), e.value("max_score", 0.0));
        if (!e.value("message", "").empty())
            body += "<p>" + escape(e.value("message", "")) + "</p>";
        body += R"(<table><tr><th class="name">test</th><th>score</th><th class="name">outcome</th></tr>)";
        for (json const& t : e.value("tests", json::array())) {
            std::string const status = t.value("status", "");
            body += fmt::format(R"(<tr><td class="name">{}</td>{}<td class="name"><span class="{}">{}</span>)",
                                escape(t.value("name", "")), score_cell(t.value("score", 0.0), t.value("max_score", 0.0)),
                                status == "passed" ? "passed" : "failed", escape(status));
            if (status != "passed" && !t.value("output", "").empty())
                body += "<pre>" + escape(t.value("output", "")) + "</pre>";
            if (t.contains("render") && t["render"].contains("images")) {
                body += R"(<div class="images">)";
                for (char const* which : {"student", "reference", "difference"}) {
                    fs::path const image = t["render"]["images"].value(which, "");
                    std::string const src = fs::absolute(image).lexically_relative(fs::absolute(folder)).generic_string();
                    body += fmt::format(R"(<img src="{}" alt="{}" title="{}">)", escape(src), which, which);
                }
                body += "</div>";
            }
            body += "</td></tr>";
        }
        body += "</table></details>";
    }
    return page(s.source.student, body);
}

}  // namespace

void write_class_report(const BatchResult& batch, const Rubric& rubric, const fs::path& out)
{
    std::vector<double> fractions;
    std::map<std::pair<std::string, std::string>, std::pair<int, int>> passes;  // (passed, graded)
    for (StudentOutcome const& s : batch.students) {
        write_text(out / "students" / s.source.student / "index.html", student_page(s, out / "students" / s.source.student));
        if (s.report.is_null())
            continue;
        double const max_score = s.report.value("max_score", 0.0);
        fractions.push_back(max_score > 0 ? s.report.value("score", 0.0) / max_score : 0);
        for (json const& e : s.report.value("exercises", json::array()))
            for (json const& t : e.value("tests", json::array())) {
                auto& [passed, graded] = passes[{e.value("name", ""), t.value("name", "")}];
                ++graded;
                passed += t.value("max_score", 0.0) > 0 && t.value("score", 0.0) >= t.value("max_score", 0.0);
            }
    }

    std::vector<double> sorted = fractions;
    std::sort(sorted.begin(), sorted.end());
    double const mean = sorted.empty() ? 0 : std::accumulate(sorted.begin(), sorted.end(), 0.0) / sorted.size();
    double const median = sorted.empty() ? 0 : sorted[sorted.size() / 2];
    std::size_t const failed = std::count_if(batch.students.begin(), batch.students.end(), [](auto& s) { return s.failed; });
    std::string body = fmt::format("<p>{} submissions graded against <code>{}</code>{}; mean {:.0f} %, median {:.0f} %.</p>",
                                   fractions.size(), escape(rubric.path.string()),
                                   failed ? fmt::format(", <span class=\"failed\">{} not graded</span>", failed) : "",
                                   100 * mean, 100 * median);
    body += "<h2>Scores</h2>" + histogram_svg(fractions);

    // the columns of the exercises graded (a batch with --exercise grades some only)
    std::vector<const RubricExercise*> columns;
    for (RubricExercise const& e : rubric.exercises)
        if (std::any_of(passes.begin(), passes.end(), [&](auto const& p) { return p.first.first == e.name; }))
            columns.push_back(&e);
    body += R"(<h2>Students</h2><table><tr><th class="name">student</th><th>total</th>)";
    for (RubricExercise const* e : columns)
        body += "<th>" + escape(e->name) + "</th>";
    body += R"(<th class="name">state</th></tr>)";
    for (StudentOutcome const& s : batch.students) {
        body += fmt::format(R"(<tr><td class="name"><a href="students/{0}/index.html">{0}</a></td>)", escape(s.source.student));
        if (s.report.is_null()) {
            body += fmt::format(R"(<td colspan="{}" class="failed">not graded: {}</td></tr>)", columns.size() + 2,
                                escape(s.error));
            continue;
        }
        body += score_cell(s.report.value("score", 0.0), s.report.value("max_score", 0.0));
        for (RubricExercise const* e : columns) {
            auto const& exercises = s.report["exercises"];
            auto const it = std::find_if(exercises.begin(), exercises.end(), [&](auto& r) { return r.value("name", "") == e->name; });
            body += it == exercises.end() ? "<td></td>" : score_cell(it->value("score", 0.0), it->value("max_score", 0.0));
        }
        body += "<td class=\"name\">" + escape(s.state) + (s.taken.missing.empty() ? "" : fmt::format(", {} missing", s.taken.missing.size())) + "</td></tr>";
    }
    body += "</table>";

    body += R"(<h2>Pass rate per test</h2><table><tr><th class="name">test</th><th>points</th><th>passed</th><th class="name"></th></tr>)";
    for (RubricExercise const& e : rubric.exercises)
        for (RubricTest const& t : e.tests) {
            auto const it = passes.find({e.name, t.name});
            if (it == passes.end())
                continue;
            auto const [passed, graded] = it->second;
            double const rate = graded ? double(passed) / graded : 0;
            body += fmt::format(R"(<tr><td class="name">{}.{}</td><td>{:g}</td><td>{}/{}</td><td class="name"><span class="bar" style="width: {:.0f}px"></span> {:.0f} %</td></tr>)",
                                escape(e.name), escape(t.name), t.points, passed, graded, 200 * rate, 100 * rate);
        }
    body += "</table>";
    write_text(out / "index.html", page("CSC-43043-EP: the class", body));
}

}  // namespace grader
