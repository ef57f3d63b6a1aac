// grader chart: the families measured on the reference and on a submission, written as data,
// charts and one page.
#include "support/grader_fixture.hpp"

#include "catalog/catalog.hpp"
#include "charts/chart.hpp"
#include "charts/label_placement.hpp"
#include "charts/noise.hpp"
#include "charts/write_charts.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <regex>
#include <set>

namespace grader::testing {
namespace {

TEST(Charts, TheParetoFrontKeepsWhatNothingBeatsOnBoth)
{
    std::vector<ChartSeries> const series = {
        {"a", {{1, 10, "cheap, bad"}, {4, 1, "dear, good"}, {5, 2, "dearer, worse"}}},
        {"b", {{2, 5, "middle"}, {3, 8, "beaten by middle"}}}};
    std::vector<ChartPoint> const front = pareto_front(series);
    ASSERT_EQ(front.size(), 3u);
    EXPECT_EQ(front[0].label, "a, cheap, bad");
    EXPECT_EQ(front[1].label, "b, middle");
    EXPECT_EQ(front[2].label, "a, dear, good");

    // a method whose exercise fails its tests is never on the front, however cheap and exact
    std::vector<ChartSeries> with_failing = series;
    with_failing.push_back({"yours", {{0.5, 0.1, "a stub"}}, true, "fails its tests: 0 of 8 passed"});
    std::vector<ChartPoint> const same = pareto_front(with_failing);
    ASSERT_EQ(same.size(), 3u);
    EXPECT_EQ(same[0].label, "a, cheap, bad");
}

TEST(Charts, DepthAndBarycentricAreChartedForTheReferenceAndTheSubmission)
{
    fs::path const out = fs::temp_directory_path() / ("charts-" + std::to_string(::getpid()));
    GraderRun const run = run_grader({"chart", "--source", (repository() / "exercises").string(), "--out", out.string(),
                                      "--family", "depth", "--family", "barycentric"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    nlohmann::json const charts = nlohmann::json::parse(read_file(out / "charts.json"));
    ASSERT_EQ(charts.size(), 3u);
    for (auto const& chart : charts) {
        std::string const id = chart["id"];
        EXPECT_TRUE(fs::exists(out / (id + ".png"))) << id;
        EXPECT_TRUE(fs::exists(out / (id + ".svg"))) << id;
        EXPECT_TRUE(fs::exists(out / (id + ".csv"))) << id;
        EXPECT_NE(read_file(out / "index.html").find(id + ".png"), std::string::npos) << id;
    }
    // the reference's depth step at z_far = 1000 is 2^-23 d^2 (f - n) / (2 n f): its ratio between the ends
    auto const named = [&](const std::string& id) {
        auto const found = std::find_if(charts.begin(), charts.end(), [&](const nlohmann::json& c) { return c["id"] == id; });
        EXPECT_NE(found, charts.end()) << "no chart " << id;
        return found == charts.end() ? nlohmann::json::object() : *found;
    };
    nlohmann::json const resolution = named("depth_resolution");
    auto const& far = resolution["series"][1];
    EXPECT_EQ(far["name"], "at z_far = 1000, reference");
    double const first = far["points"][0]["y"], last = far["points"].back()["y"];
    double const z_first = far["points"][0]["x"], z_last = far["points"].back()["x"];
    double const expected = ((1000 - z_first) / z_first) / ((1000 - z_last) / z_last);
    EXPECT_NEAR(first / last, expected, 1e-4 * expected);
    // the stub returns nullopt for every sliver: charted as such, and drawn apart, for it fails
    // barycentric's tests (the slivers at the bottom would look best)
    nlohmann::json const sliver_chart = named("barycentric_slivers");
    nlohmann::json const slivers = sliver_chart["series"];
    ASSERT_EQ(slivers.size(), 2u);
    EXPECT_EQ(slivers[1]["name"], "yours");
    for (auto const& p : slivers[1]["points"])
        EXPECT_EQ(p["label"], "nullopt");
    EXPECT_EQ(slivers[0]["failing"], "");
    std::string const failing = slivers[1]["failing"];
    EXPECT_EQ(failing.rfind("fails its tests: 0 of 12 passed", 0), 0u) << failing;
    EXPECT_NE(sliver_chart["notes"].dump().find("drawn grey and hollow"), std::string::npos) << sliver_chart["notes"];
    EXPECT_NE(read_file(out / "barycentric_slivers.svg").find("yours (fails its tests: 0 of 12 passed)"), std::string::npos)
        << "the legend says so";
    EXPECT_NE(run.output.find("note: barycentric_slivers: barycentric fails its tests: 0 of 12 passed"), std::string::npos)
        << run.output;
    // the depth charts are matrices': the stub's perspective() fails too
    EXPECT_NE(named("depth_resolution")["notes"].dump().find("matrices fails its tests"), std::string::npos);
    fs::remove_all(out);
}

// env_mapping's directions against the exact ones: a refraction that forgets total internal
// reflection is 180 degrees off beyond the critical angle, and nowhere else; the reference is
// within float's precision everywhere.
TEST(Charts, TheDirectionsShowWhereARefractionForgetsTotalInternalReflection)
{
    fs::path const folder = copy_of_solutions();
    fs::path const shader = folder / "shaders/env_mapping.glsl";
    write_file(shader, mutate(read_file(shader), {{"    if (k < 0.0)\n        return vec3(0.0);\n", ""}}));
    fs::path const out = folder / "charts";
    GraderRun const run = run_grader({"chart", "--source", folder.string(), "--out", out.string(), "--family", "directions"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    nlohmann::json const charts = nlohmann::json::parse(read_file(out / "charts.json"));
    ASSERT_EQ(charts.size(), 1u);
    EXPECT_EQ(charts[0]["family"], "directions");
    std::map<std::string, nlohmann::json> series;
    for (auto const& s : charts[0]["series"])
        series[s["name"]] = s["points"];
    ASSERT_EQ(series.size(), 6u) << charts[0]["series"].dump();
    for (auto const& [name, points] : series) {
        ASSERT_GE(points.size(), 20u) << name;
        bool const wrong_side = name == "refracted out of glass, yours";
        for (auto const& p : points) {
            double const degrees = p["x"], error = p["y"];
            if (wrong_side && degrees > 41.85)
                EXPECT_EQ(error, 180) << name << " at " << degrees << " degrees: totally reflected";
            else
                EXPECT_LT(error, 0.01) << name << " at " << degrees << " degrees";
        }
    }
    fs::remove_all(folder);
}

// Two labels at one point: the second goes to its left; a third has no room and is left out, as is
// one that would run off the canvas on both sides. The tics of a log axis within a decade.
TEST(Charts, LabelsArePlacedApartOrLeftOut)
{
    Chart chart{.id = "c", .title = "t"};
    chart.series = {{"a", {{5, 5, "64 steps"}, {10, 10, "far away, at the edge"}, {1, 1, ""}}},
                    {"b", {{5, 5, "64 steps"}}},
                    {"c", {{5, 5, "64 steps"}}}};
    std::optional<PlotFrame> const frame = frame_of(chart);
    ASSERT_TRUE(frame);
    std::vector<std::vector<LabelSide>> const sides = place_labels(chart, *frame);
    EXPECT_EQ(sides[0][0], LabelSide::right);
    EXPECT_EQ(sides[0][1], LabelSide::left) << "at the right edge: to the left of its point";
    EXPECT_EQ(sides[1][0], LabelSide::left);
    EXPECT_EQ(sides[2][0], LabelSide::left_out);
    EXPECT_EQ(sides[0][2], LabelSide::left_out) << "no label";
    auto const expect_tics = [](double lo, double hi, const std::vector<double>& expected) {
        std::vector<double> const tics = log_tics(lo, hi);
        ASSERT_EQ(tics.size(), expected.size()) << lo << " .. " << hi;
        for (std::size_t k = 0; k < tics.size(); ++k)
            EXPECT_NEAR(tics[k], expected[k], 1e-9 * expected[k]) << lo << " .. " << hi;
    };
    expect_tics(0.6, 3, {0.6, 0.7, 0.8, 0.9, 1, 2, 3});  // 1 and 2 alone would be too few
    expect_tics(0.5, 40, {0.5, 1, 2, 5, 10, 20});
    expect_tics(0.01, 12, {0.01, 0.1, 1, 10});  // over three decades, the powers of ten alone
    EXPECT_FALSE(frame_of(Chart{.id = "empty"}));
}

// Values a measurement may give (two a rounding apart, the doubles' ends, NaN) draw a chart, and
// a chart gnuplot cannot draw would cost its own images only: red team 20's stopped them all.
TEST(Charts, OddValuesDrawAndStopNoOtherChart)
{
    double const nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<Chart> charts = {
        Chart{.id = "close", .title = "t", .series = {{"a", {{1, 0.5, "p"}, {2, 0.5 - 1e-15, "q"}}}}},
        Chart{.id = "huge", .title = "t", .series = {{"a", {{1, 1e308, ""}, {2, -1e308, ""}, {3, 1, ""}}}}},
        Chart{.id = "decades", .title = "t", .log_x = true, .log_y = true,
              .series = {{"a", {{1e-300, 1, ""}, {1e300, 2, ""}, {1, nan, ""}, {2, 3, ""}}}}},
        Chart{.id = "plain", .title = "t", .series = {{"a", {{1, 1, "one"}, {2, 2, "two"}}}}}};
    fs::path const out = fs::temp_directory_path() / ("odd-charts-" + std::to_string(::getpid()));
    ChartFiles const files = write_charts(charts, out, "here");
    EXPECT_EQ(files.gnuplot_problem, "");
    for (Chart const& chart : charts)
        EXPECT_TRUE(fs::exists(out / (chart.id + ".png"))) << chart.id;
    fs::remove_all(out);
}

// Costs whose spreads overlap are noise, and the chart says so; apart, they are not.
TEST(Charts, ACostDifferenceSmallerThanItsSpreadIsMarkedAsNoise)
{
    Chart chart{.id = "c", .title = "t"};
    chart.series = {{"a, reference", {cost_on_x({1.0, 0.9, 1.1}, 0.5, "8 steps"), cost_on_x({2.0, 1.9, 2.1}, 0.1, "16 steps")}},
                    {"a, yours", {cost_on_x({1.05, 1.0, 1.2}, 0.5, "8 steps"), cost_on_x({3.0, 2.8, 3.2}, 0.1, "16 steps")}}};
    mark_noise(chart);
    EXPECT_EQ(chart.noise.rfind("1 of the 2 pairs of costs compared differ by less than their spread", 0), 0u) << chart.noise;
    EXPECT_NE(chart.noise.find("\"a, reference\" and \"a, yours\" at 8 steps"), std::string::npos) << chart.noise;

    Chart apart = chart;
    apart.noise.clear();
    apart.series[1].points[0] = cost_on_x({1.5, 1.4, 1.6}, 0.5, "8 steps");
    mark_noise(apart);
    EXPECT_EQ(apart.noise, "");

    // by the place on the other axis where points have no label: costs on y at the same x
    Chart on_y{.id = "y", .title = "t"};
    on_y.series = {{"integer", {cost_on_y(10, {5, 4, 6}, "")}}, {"float", {cost_on_y(10, {5.5, 5.2, 7}, "")}}};
    mark_noise(on_y);
    EXPECT_NE(on_y.noise.find("\"integer\" and \"float\" at 10"), std::string::npos) << on_y.noise;
}

// The solution's scanline calls barycentric() for every pixel: measured with its own barycentric,
// in its process, not through the references' process (which took four minutes, and timed out).
TEST(Charts, AScanlineIsTimedWithItsOwnBarycentric)
{
    fs::path const out = fs::temp_directory_path() / ("charts-raster-" + std::to_string(::getpid()));
    GraderRun const run = run_grader({"chart", "--source", (repository() / "solutions").string(), "--out", out.string(),
                                      "--family", "rasterization"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    for (auto const& chart : nlohmann::json::parse(read_file(out / "charts.json"))) {
        EXPECT_TRUE(chart["notes"].empty()) << chart["id"] << ": " << chart["notes"];
        for (auto const& s : chart["series"]) {
            EXPECT_FALSE(s["points"].empty()) << chart["id"] << ", " << s["name"];
            if (chart["id"] != "bresenham_error")
                for (auto const& p : s["points"])
                    EXPECT_TRUE(p.contains("y_spread")) << chart["id"] << ", " << s["name"] << ": a timed cost has its spread";
        }
    }
    fs::remove_all(out);
}

// The points' labels of a chart's SVG (gnuplot's 8-point texts) as boxes, in pixels: a character
// 4 pixels wide (write_charts.cpp places them as if 5), 8 high over the baseline.
struct DrawnLabel {
    std::string text;
    double x0, y0, x1, y1;
};
std::vector<DrawnLabel> labels_drawn(const std::string& svg)
{
    std::regex const label(R"re(<g transform="translate\(([-0-9.]+),([-0-9.]+)\)"[^>]*font-size="8\.00"\s+text-anchor="(start|end)">\s*<text>([^<]*)</text>)re");
    std::vector<DrawnLabel> drawn;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), label); it != std::sregex_iterator(); ++it) {
        std::string const text = (*it)[4];
        std::size_t characters = 0;
        for (std::size_t k = 0; k < text.size(); ++k)  // an entity (&amp;) or a UTF-8 sequence is one character
            if (text[k] == '&')
                k = text.find(';', k), ++characters;
            else
                characters += (static_cast<unsigned char>(text[k]) & 0xc0) != 0x80;
        double const x = std::stod((*it)[1]), y = std::stod((*it)[2]), w = 4.0 * double(characters);
        double const x0 = (*it)[3] == "start" ? x : x - w;
        drawn.push_back({text, x0, y - 8, x0 + w, y + 1});
    }
    return drawn;
}

// No label over another, none cut at the canvas's edges ("64 ste", "1212").
void expect_labels_apart(const fs::path& svg_file)
{
    std::vector<DrawnLabel> const drawn = labels_drawn(read_file(svg_file));
    for (std::size_t a = 0; a < drawn.size(); ++a) {
        DrawnLabel const& l = drawn[a];
        EXPECT_TRUE(l.x0 >= 0 && l.x1 <= 880 && l.y0 >= 0 && l.y1 <= 560) << svg_file << ": \"" << l.text << "\" is cut";
        for (std::size_t b = a + 1; b < drawn.size(); ++b) {
            DrawnLabel const& o = drawn[b];
            EXPECT_FALSE(l.x0 < o.x1 && o.x0 < l.x1 && l.y0 < o.y1 && o.y0 < l.y1)
                << svg_file << ": \"" << l.text << "\" at (" << l.x0 << ", " << l.y0 << ") overlaps \"" << o.text
                << "\" at (" << o.x0 << ", " << o.y0 << ")";
        }
    }
}

TEST(Charts, EveryFamilyIsChartedForBothSides)
{
    fs::path const out = fs::temp_directory_path() / ("charts-all-" + std::to_string(::getpid()));
    GraderRun const run = run_grader({"chart", "--source", alternatives().string(), "--out",
                                      out.string()});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    nlohmann::json const charts = nlohmann::json::parse(read_file(out / "charts.json"));
    std::set<std::string> families;
    std::size_t labels = 0;
    for (auto const& chart : charts) {
        families.insert(chart["family"].get<std::string>());
        EXPECT_TRUE(chart["notes"].empty()) << chart["id"] << ": " << chart["notes"];
        bool reference = false, yours = false;
        for (auto const& s : chart["series"]) {
            EXPECT_FALSE(s["points"].empty()) << chart["id"] << ", " << s["name"];
            std::string const name = s["name"];
            reference = reference || name.find("reference") != std::string::npos;
            yours = yours || name.find("yours") != std::string::npos;
        }
        EXPECT_TRUE(reference && yours) << chart["id"] << " must show the reference and the submission";
        EXPECT_TRUE(fs::exists(out / (chart["id"].get<std::string>() + ".png"))) << chart["id"];
        expect_labels_apart(out / (chart["id"].get<std::string>() + ".svg"));
        labels += labels_drawn(read_file(out / (chart["id"].get<std::string>() + ".svg"))).size();
    }
    EXPECT_GT(labels, 20u) << "the points keep labels where they fit";
    std::size_t declared = 0;
    for (ExerciseSpec const& exercise : catalog())
        for (ChartMaker const& maker : exercise.charts) {
            EXPECT_EQ(families.count(maker.family), 1u) << exercise.name << ": " << maker.family;
            ++declared;
        }
    EXPECT_GE(declared, 9u);
    fs::remove_all(out);
}

TEST(Charts, AnUnknownFamilyIsAUsageError)
{
    GraderRun const run = run_grader({"chart", "--family", "teapots"});
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.output.find("--family teapots: unknown"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace grader::testing
