// `grader release`: the starter kit, checked as a student and GitHub Classroom would use it. It
// holds no solution and no hidden test; the `run:` steps of its classroom workflow, run as
// written in the kit, build its grader from the kit alone and grade: the stubs earn nothing,
// the solutions copied in earn every public point (the speed test included, against the
// prebuilt reference). Slow (a whole build): in the package tests.
#include "support/grader_fixture.hpp"

#include "rubric/rubric.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sstream>

namespace grader::testing {
namespace {

ScriptRun run_in(const fs::path& folder, const std::string& script, const std::vector<std::string>& environment,
                 double seconds)
{
    return run_script({"/bin/bash", "--noprofile", "--norc", "-eo", "pipefail", "-c", script}, environment, seconds,
                      folder);  // as GitHub runs `run:`
}
// The `run:` steps of a workflow, in order: `run: command` or `run: |` and the lines indented below it.
std::vector<std::string> run_steps(const std::string& workflow)
{
    std::vector<std::string> steps;
    std::istringstream in(workflow);
    std::string line;
    std::size_t block_indent = std::string::npos;
    while (std::getline(in, line)) {
        std::size_t const indent = line.find_first_not_of(' ');
        if (block_indent != std::string::npos) {
            if (indent != std::string::npos && indent >= block_indent) {
                steps.back() += line.substr(block_indent) + "\n";
                continue;
            }
            if (indent != std::string::npos)
                block_indent = std::string::npos;
        }
        std::size_t const run = line.find("run: ");
        if (run == std::string::npos || run != indent)
            continue;
        std::string const command = line.substr(run + 5);
        if (command == "|") {
            steps.emplace_back();
            block_indent = indent + 2;
        } else {
            steps.push_back(command + "\n");
        }
    }
    return steps;
}

// What the grade step handed GitHub Classroom's reporter: GITHUB_OUTPUT's result=BASE64
nlohmann::json classroom_result(const fs::path& kit, const fs::path& output)
{
    ScriptRun const decoded = run_in(kit, "sed -n 's/^result=//p' '" + output.string() + "' | tail -1 | base64 -d", {}, 10);
    EXPECT_TRUE(decoded.succeeded) << decoded.output;
    return nlohmann::json::parse(decoded.output);
}

double total(const nlohmann::json& result)
{
    double sum = 0;
    for (auto const& t : result["tests"])
        sum += t["score"].get<double>();
    return sum;
}

TEST(Release, TheKitBuildsAloneAndGradesWithoutSolutions)
{
    fs::path const root = fresh_folder("release");
    nlohmann::ordered_json rubric = nlohmann::ordered_json::parse(read_file(repository() / "grader.json"));
    rubric["exercises"]["barycentric"]["tests"]["ray_grazing_edge"]["visibility"] = "hidden";
    rubric["exercises"]["bresenham"]["tests"]["all_octants"]["visibility"] = "hidden";
    write_file(root / "grader.json", rubric.dump(2));
    Rubric const full = load_rubric(repository() / "grader.json");
    // the hidden tests are left out, and the timed ones (no reference to time against)
    double timed_points = 0;
    std::size_t timed_tests = 0;
    std::string timed_names;
    for (RubricExercise const& e : full.exercises)
        for (RubricTest const& t : e.tests)
            if (t.timed) {
                timed_points += t.points;
                timed_tests += 1;
                timed_names += (timed_names.empty() ? "" : ", ") + e.name + "." + t.name;
            }
    EXPECT_GE(timed_tests, 4u) << timed_names;
    double const public_points = full.max_score() -
                                 rubric["exercises"]["barycentric"]["tests"]["ray_grazing_edge"]["points"].get<double>() -
                                 rubric["exercises"]["bresenham"]["tests"]["all_octants"]["points"].get<double>() -
                                 timed_points;
    std::size_t public_tests = 0;
    for (RubricExercise const& e : full.exercises)
        public_tests += e.tests.size();
    public_tests -= 2 + timed_tests;
    fs::path const kit = root / "kit";
    GraderRun const made = run_grader({"release", kit.string(), "--rubric", (root / "grader.json").string()});
    ASSERT_EQ(made.exit_code, 0) << made.output;
    EXPECT_NE(made.output.find("Hidden tests left out (2): barycentric.ray_grazing_edge, bresenham.all_octants"),
              std::string::npos) << made.output;
    EXPECT_NE(made.output.find(fmt::format("Timed tests left out ({}; the kit has no reference to time against): {}\n",
                                           timed_tests, timed_names)),
              std::string::npos) << made.output;

    // nothing of the solutions (not even compiled: no file holds the marker every object made from
    // solutions/ carries), of the hidden tests, or of the grader's own tests
    EXPECT_FALSE(fs::exists(kit / "solutions"));
    EXPECT_FALSE(fs::exists(kit / "tests"));
    for (auto const& f : fs::recursive_directory_iterator(kit)) {
        EXPECT_NE(f.path().filename(), "tests") << f.path() << ": an exercise's own tests (its alternative solutions)";
        EXPECT_NE(f.path().filename(), "calibration.json") << f.path() << ": an exercise's mutations of its reference";
    }
    std::vector<std::string> solutions;  // and the solutions written differently
    for (fs::path const folder : exercise_test_folders())
        for (auto const& f : fs::recursive_directory_iterator(folder))
            if (f.is_regular_file())
                solutions.push_back(read_file(f.path()));
    for (auto const& f : fs::recursive_directory_iterator(repository() / "solutions"))
        if (f.is_regular_file())
            solutions.push_back(read_file(f.path()));
    std::string const marker = "csc43043-reference-marker-";
    for (auto const& f : fs::recursive_directory_iterator(kit))
        if (f.is_regular_file()) {
            std::string const text = read_file(f.path());
            for (std::string const& solution : solutions)
                EXPECT_NE(text, solution) << f.path() << " is a solution";
            EXPECT_EQ(text.find(marker), std::string::npos) << f.path() << " holds a reference's code";
        }
    std::string const kit_rubric = read_file(kit / "grader.json");
    EXPECT_EQ(kit_rubric.find("ray_grazing_edge"), std::string::npos);
    EXPECT_EQ(kit_rubric.find("all_octants"), std::string::npos);
    EXPECT_EQ(read_file(kit / "prebuilt/reference/barycentric.jsonl").find("ray_grazing_edge"), std::string::npos);
    EXPECT_NE(read_file(kit / "prebuilt/reference/barycentric.jsonl").find("\"begin\":\"ray_hits\""), std::string::npos);

    // GitHub Classroom's job, its steps as written: build, then grade the stubs
    std::vector<std::string> const steps = run_steps(read_file(kit / ".github/workflows/classroom.yml"));
    ASSERT_EQ(steps.size(), 2u) << "the build and the grade";
    fs::path const output = root / "github_output";
    std::vector<std::string> const environment = {"GITHUB_OUTPUT=" + output.string()};
    ScriptRun const build = run_in(kit, steps[0], environment, 1500);  // a busy 2-core machine: minutes
    ASSERT_TRUE(build.succeeded) << build.output;
    ScriptRun const stubs = run_in(kit, steps[1], environment, 300);
    ASSERT_TRUE(stubs.succeeded) << stubs.output;
    nlohmann::json const nothing = classroom_result(kit, output);
    EXPECT_EQ(nothing["status"], "fail");
    EXPECT_EQ(nothing["max_score"], public_points);
    EXPECT_EQ(total(nothing), 0);
    EXPECT_EQ(nothing["tests"].size(), public_tests);

    // a student who solved everything
    for (auto const& f : fs::recursive_directory_iterator(repository() / "solutions"))
        if (f.is_regular_file())
            fs::copy_file(f.path(), kit / "exercises" / f.path().lexically_relative(repository() / "solutions"),
                          fs::copy_options::overwrite_existing);
    ScriptRun const solved = run_in(kit, steps[1], environment, 300);
    ASSERT_TRUE(solved.succeeded) << solved.output;
    nlohmann::json const everything = classroom_result(kit, output);
    EXPECT_EQ(everything["status"], "pass") << everything.dump(1).substr(0, 4000);
    EXPECT_EQ(total(everything), public_points);
    for (auto const& t : everything["tests"])
        EXPECT_EQ(t["status"], "pass") << t["name"] << ": " << t["message"];
    EXPECT_TRUE(fs::exists(kit / "grader-report/images/phong/render_flat.student.png")) << "the images a student looks at";

    GraderRun const again = run_grader({"release", kit.string()});
    EXPECT_EQ(again.exit_code, 2);
    EXPECT_NE(again.output.find("is not empty"), std::string::npos) << again.output;
    fs::remove_all(root);
}

}  // namespace
}  // namespace grader::testing
