#include "write_charts.hpp"

#include "charts/label_placement.hpp"
#include "files/csv.hpp"
#include "files/temporary_folder.hpp"
#include "files/text_files.hpp"
#include "process/process.hpp"
#include "report/page_template.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <optional>
#include <tuple>

namespace grader {

namespace {

namespace fs = std::filesystem;

// a string in a gnuplot script
std::string gnuplot_string(const std::string& text)
{
    std::string out = "\"";
    for (char c : text)
        out += c == '"' ? std::string("\\\"") : std::string(1, c);
    return out + "\"";
}

// One gnuplot script per chart: a PNG for the page, an SVG for print.
std::string gnuplot_script(const Chart& chart, const fs::path& folder)
{
    std::vector<ChartPoint> const front = chart.pareto ? pareto_front(chart.series) : std::vector<ChartPoint>{};
    std::string data;  // inline data blocks, one per series (and the front)
    // columns: x y label, then the spreads of x and of y (x x, y y where it has none)
    auto const block = [&](const std::string& name, const std::vector<ChartPoint>& points) {
        data += "$" + name + " << EOD\n";
        for (ChartPoint const& p : points) {
            Spread const xs = p.x_spread.value_or(Spread{p.x, p.x}), ys = p.y_spread.value_or(Spread{p.y, p.y});
            data += fmt::format("{:.9g} {:.9g} {} {:.9g} {:.9g} {:.9g} {:.9g}\n", p.x, p.y, gnuplot_string(p.label), xs.low,
                                xs.high, ys.low, ys.high);
        }
        data += "EOD\n";
    };
    // the labels, placed beforehand in a frame fixed here (charts/label_placement.hpp)
    std::optional<PlotFrame> const frame = frame_of(chart);
    std::vector<std::vector<LabelSide>> const sides = frame ? place_labels(chart, *frame) : std::vector<std::vector<LabelSide>>{};
    std::vector<std::pair<std::vector<ChartPoint>, std::vector<ChartPoint>>> labels(chart.series.size());  // right, left
    for (std::size_t k = 0; k < sides.size(); ++k)
        for (std::size_t p = 0; p < sides[k].size(); ++p)
            if (sides[k][p] != LabelSide::left_out)
                (sides[k][p] == LabelSide::right ? labels[k].first : labels[k].second).push_back(chart.series[k].points[p]);
    for (std::size_t k = 0; k < chart.series.size(); ++k) {
        block("s" + std::to_string(k), chart.series[k].points);
        block("r" + std::to_string(k), labels[k].first);
        block("l" + std::to_string(k), labels[k].second);
    }
    if (!front.empty())
        block("front", front);

    std::string plot;
    std::string const colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
    for (std::size_t k = 0; k < chart.series.size(); ++k) {
        ChartSeries const& s = chart.series[k];
        if (s.points.empty())
            continue;
        bool const failing = !s.failing.empty();  // grey, hollow, dotted: apart from what passes
        std::string const colour = failing ? "#9a9a9a" : colours[k % 6];
        bool const yours = is_students(s);  // dashed, open points: visible over the reference's
        plot += fmt::format("$s{} using 1:2 with {} lw 2 dt {} pt {} ps {} lc rgb '{}' title {}, ", k,
                            s.lines ? "linespoints" : "points", failing ? 3 : yours ? 2 : 1, yours || failing ? 6 : 7,
                            yours ? 1.6 : 0.9, colour, gnuplot_string(failing ? s.name + " (" + s.failing + ")" : s.name));
        auto const spread = [&](bool on_x) {
            return std::any_of(s.points.begin(), s.points.end(),
                               [&](const ChartPoint& p) { return bool(on_x ? p.x_spread : p.y_spread); });
        };
        if (spread(true))
            plot += fmt::format("$s{} using 1:2:4:5 with xerrorbars pt 0 lw 1 lc rgb '{}' notitle, ", k, colour);
        if (spread(false))
            plot += fmt::format("$s{} using 1:2:6:7 with yerrorbars pt 0 lw 1 lc rgb '{}' notitle, ", k, colour);
        if (!labels[k].first.empty())
            plot += fmt::format("$r{} using 1:2:3 with labels offset char 0.6,0.6 left font ',8' tc rgb '{}' notitle, ", k, colour);
        if (!labels[k].second.empty())
            plot += fmt::format("$l{} using 1:2:3 with labels offset char -0.6,0.6 right font ',8' tc rgb '{}' notitle, ", k,
                                colour);
    }
    if (!front.empty())
        plot += "$front using 1:2 with steps lw 6 lc rgb '#80808080' title 'Pareto front (nothing beats it on both)', ";
    if (plot.empty())
        plot = "NaN notitle, ";
    plot.resize(plot.size() - 2);

    std::string settings = fmt::format("reset\nset title {} font ',13'\nset xlabel {}\nset ylabel {}\n", gnuplot_string(chart.title),
                                       gnuplot_string(chart.x_label), gnuplot_string(chart.y_label));
    settings += "set format x '%g'\nset format y '%g'\n";
    settings += "set grid\nset key outside bottom center horizontal font ',9'\nset border 3\nset tics nomirror\n";
    if (chart.log_x)
        settings += "set logscale x\n";
    if (chart.log_y)
        settings += "set logscale y\n";
    if (frame)
        settings += fmt::format("set lmargin at screen {}\nset rmargin at screen {}\nset bmargin at screen {}\n"
                                "set tmargin at screen {}\nset xrange [{:.17g}:{:.17g}]\nset yrange [{:.17g}:{:.17g}]\n",
                                PlotFrame::left, PlotFrame::right, PlotFrame::bottom, PlotFrame::top, frame->x_min,
                                frame->x_max, frame->y_min, frame->y_max);
    for (auto [axis, log, lo, hi] : {std::tuple{"x", chart.log_x, frame ? frame->x_min : 0, frame ? frame->x_max : 0},
                                     std::tuple{"y", chart.log_y, frame ? frame->y_min : 0, frame ? frame->y_max : 0}}) {
        std::vector<double> const tics = log ? log_tics(lo, hi) : std::vector<double>{};
        std::string list;
        for (double t : tics)
            list += fmt::format("{}{:.6g}", list.empty() ? "" : ", ", t);
        if (!list.empty())  // a fixed range within a decade would show one tic, or none
            settings += fmt::format("set {}tics ({})\n", axis, list);
    }
    std::string script = data + settings;
    std::string const size = fmt::format("size {},{}", PlotFrame::width, PlotFrame::height);
    for (auto [terminal, extension] : {std::pair{"pngcairo " + size + " font 'sans,10' noenhanced", ".png"},
                                       std::pair{"svg " + size + " font 'sans,10' dynamic noenhanced", ".svg"}})
        script += fmt::format("set terminal {}\nset output {}\nplot {}\nunset output\n", terminal,
                              gnuplot_string((folder / (chart.id + extension)).string()), plot);
    return script;
}

nlohmann::json page_view(const std::vector<Chart>& charts, const std::string& source)
{
    nlohmann::json families = nlohmann::json::array();
    for (Chart const& chart : charts) {
        if (families.empty() || families.back()["family"] != chart.family)
            families.push_back({{"family", chart.family}, {"charts", nlohmann::json::array()}});
        families.back()["charts"].push_back(
            {{"id", chart.id}, {"title", chart.title}, {"caption", chart.caption}, {"notes", chart.notes}, {"noise", chart.noise}});
    }
    return {{"source", source}, {"families", families}};
}

}  // namespace

ChartFiles write_charts(const std::vector<Chart>& charts, const fs::path& folder, const std::string& source)
{
    fs::create_directories(folder);
    ChartFiles files;
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    std::string script;
    std::vector<std::pair<std::string, std::string>> scripts;  // each chart's, run alone: one that fails costs its images only
    for (Chart const& chart : charts) {
        nlohmann::ordered_json series = nlohmann::ordered_json::array();
        std::string csv = csv_row({"series", "x", "y", "label"});
        for (ChartSeries const& s : chart.series) {
            nlohmann::ordered_json points = nlohmann::ordered_json::array();
            for (ChartPoint const& p : s.points) {
                points.push_back({{"x", p.x}, {"y", p.y}, {"label", p.label}});
                for (auto [key, spread] : {std::pair{"x_spread", &p.x_spread}, std::pair{"y_spread", &p.y_spread}})
                    if (*spread)
                        points.back()[key] = {(*spread)->low, (*spread)->high};
                csv += csv_row({s.name, fmt::format("{:.9g}", p.x), fmt::format("{:.9g}", p.y), p.label});
            }
            series.push_back({{"name", s.name}, {"points", points}, {"failing", s.failing}});
        }
        write_text(folder / (chart.id + ".csv"), csv);
        files.written.push_back(folder / (chart.id + ".csv"));
        nlohmann::ordered_json front = nlohmann::ordered_json::array();
        if (chart.pareto)
            for (ChartPoint const& p : pareto_front(chart.series))
                front.push_back({{"x", p.x}, {"y", p.y}, {"label", p.label}});
        all.push_back({{"id", chart.id}, {"family", chart.family}, {"title", chart.title}, {"x", chart.x_label},
                       {"y", chart.y_label}, {"series", series}, {"pareto_front", front}, {"caption", chart.caption},
                       {"notes", chart.notes}, {"noise", chart.noise}});
        scripts.emplace_back(chart.id, gnuplot_script(chart, folder));
        script += scripts.back().second;
    }
    std::ofstream(folder / "charts.json") << all.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    std::ofstream(folder / "charts.gnuplot") << script;
    write_text(folder / "index.html", render_page("Speed against accuracy", charts_page_template(), page_view(charts, source)));
    files.written.insert(files.written.end(), {folder / "charts.json", folder / "index.html"});

    TemporaryFolder const work("grader-gnuplot");
    for (auto const& [id, text] : scripts) {
        fs::path const file = work.path() / (id + ".gnuplot");
        write_text(file, text);
        SpawnOptions options;
        options.argv = {"/usr/bin/gnuplot", file.string()};
        options.environment = minimal_environment();
        try {
            CommandResult const r = run_command(options, 120, 1 << 20);
            if (!r.succeeded())
                files.gnuplot_problem += (files.gnuplot_problem.empty() ? "" : "\n") + id + ": gnuplot failed: " + r.output;
        } catch (std::exception const& e) {
            files.gnuplot_problem = std::string("cannot run gnuplot (install gnuplot-nox): ") + e.what();
            break;
        }
    }
    for (Chart const& chart : charts)
        for (char const* extension : {".png", ".svg"})
            if (fs::exists(folder / (chart.id + extension)))
                files.written.push_back(folder / (chart.id + extension));
    return files;
}

}  // namespace grader
