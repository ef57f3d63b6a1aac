// grader chart: the families measured on the reference and on a submission, written as data,
// charts and one page.
#include "support/grader_fixture.hpp"

#include "catalog/catalog.hpp"
#include "charts/chart.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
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
    // the stub returns nullopt for every sliver: charted as such
    nlohmann::json const slivers = named("barycentric_slivers")["series"];
    ASSERT_EQ(slivers.size(), 2u);
    EXPECT_EQ(slivers[1]["name"], "yours");
    for (auto const& p : slivers[1]["points"])
        EXPECT_EQ(p["label"], "nullopt");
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

TEST(Charts, EveryFamilyIsChartedForBothSides)
{
    fs::path const out = fs::temp_directory_path() / ("charts-all-" + std::to_string(::getpid()));
    GraderRun const run = run_grader({"chart", "--source", alternatives().string(), "--out",
                                      out.string()});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    nlohmann::json const charts = nlohmann::json::parse(read_file(out / "charts.json"));
    std::set<std::string> families;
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
    }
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
