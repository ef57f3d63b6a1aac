// Known-wrong implementations lose points on the tests that concern them. Each is the reference
// solution with one mistake a student makes (a mutation, listed in its exercise's folder:
// harness/exercises/NAME/tests/calibration.json): the tests named must fail. Together
// with the alternatives that earn full marks (grading_test.cpp), this is the evidence that the
// tests separate right from wrong.
#include "support/grader_fixture.hpp"

#include "catalog/catalog.hpp"
#include "rubric/rubric.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

namespace grader::testing {
namespace {

struct Mistake {
    std::string name, exercise;
    std::vector<Replacement> changes;
    std::set<std::string> must_fail;
    std::string file = "";  // the file changed, when not the exercise's source file
    std::set<std::string> must_pass = {};  // tests the mistake must not cost: one mistake, the tests of it only
};

void PrintTo(const Mistake& mistake, std::ostream* out) { *out << mistake.name; }

class Calibration : public ::testing::TestWithParam<Mistake> {};

// Without a seed (the public cases, a student's own runs) and under one (the cases moved and
// drawn for a student, cases/variation.hpp): the moved cases still test what they were made for.
TEST_P(Calibration, LosesPointsWhereItIsWrong)
{
    Mistake const& mistake = GetParam();
    for (std::string const seed : {"", "mallory"}) {
        nlohmann::json const report =
            grade_mutant(mistake.exercise, mistake.changes, mistake.file,
                         seed.empty() ? std::vector<std::string>{} : std::vector<std::string>{"--seed", seed});
        ASSERT_FALSE(report.is_null());
        auto const& exercise = exercise_of(report, mistake.exercise);
        ASSERT_EQ(exercise["status"], "graded") << exercise["build"]["log"];
        for (std::string const& test : mistake.must_fail) {
            auto const& t = test_of(report, mistake.exercise, test);
            EXPECT_NE(t["status"], "passed") << mistake.name << " must fail " << test << " (seed \"" << seed << "\")";
            if (t.contains("render"))  // continuous: a wrong formula keeps at most the blob cap
                EXPECT_LE(t["score"].get<double>(), 0.25 * t["max_score"].get<double>()) << mistake.name << ", " << test;
            else
                EXPECT_EQ(t["score"], 0) << mistake.name << ", " << test << " (seed \"" << seed << "\")";
        }
        for (std::string const& test : mistake.must_pass)
            EXPECT_EQ(test_of(report, mistake.exercise, test)["status"], "passed")
                << mistake.name << " must not cost " << test << " (seed \"" << seed << "\")";
        EXPECT_LT(exercise["score"], exercise["max_score"]);
    }
}

// Each exercise's calibration, harness/exercises/NAME/tests/calibration.json: "known_wrong" (the
// mistakes above) and "correct_rewrites" (below), each with its "changes" to the reference.
nlohmann::json calibration_of(const std::string& exercise)
{
    fs::path const file = repository() / "harness/exercises" / exercise / "tests/calibration.json";
    std::ifstream in(file);
    if (!in)
        return nlohmann::json::object();
    return nlohmann::json::parse(in);  // a mistake in it stops the suite, naming the file
}

std::vector<Replacement> changes_of(const nlohmann::json& entry)
{
    std::vector<Replacement> changes;
    for (nlohmann::json const& change : entry.at("changes"))
        changes.push_back({change.at("find"), change.at("replace")});
    return changes;
}

std::vector<Mistake> mistakes()
{
    std::vector<Mistake> all;
    for (ExerciseSpec const& exercise : catalog())
        for (nlohmann::json const& m : calibration_of(exercise.name).value("known_wrong", nlohmann::json::array()))
            all.push_back({m.at("name"), exercise.name, changes_of(m), m.at("must_fail"), m.value("file", ""),
                           m.value("must_pass", std::set<std::string>{})});
    return all;
}

TEST(Calibration, EveryExerciseHasKnownWrongVariants)
{
    std::set<std::string> names;
    for (Mistake const& m : mistakes()) {
        EXPECT_TRUE(names.insert(m.name).second) << m.name << " is named twice";
        EXPECT_FALSE(m.must_fail.empty()) << m.name << " must fail some test";
    }
    for (ExerciseSpec const& exercise : catalog()) {
        nlohmann::json const calibration = calibration_of(exercise.name);
        EXPECT_GE(calibration.value("known_wrong", nlohmann::json::array()).size(), 3u)
            << "harness/exercises/" << exercise.name << "/tests/calibration.json: three known-wrong variants at least";
        for (auto const& [key, value] : calibration.items())
            EXPECT_TRUE(key == "known_wrong" || key == "correct_rewrites" || key == "slow")
                << exercise.name << ": " << key << " is not a calibration";
    }
}

INSTANTIATE_TEST_SUITE_P(KnownWrong, Calibration, ::testing::ValuesIn(mistakes()),
                         [](const ::testing::TestParamInfo<Mistake>& info) { return info.param.name; });

// The other side of the evidence: rewrites that change the arithmetic, not the result, keep
// full marks on every test (renders included), as does a different driver.
struct Rewrite {
    std::string name, exercise;
    std::vector<Replacement> changes;
};

void PrintTo(const Rewrite& rewrite, std::ostream* out) { *out << rewrite.name; }

class Equivalent : public ::testing::TestWithParam<Rewrite> {};

TEST_P(Equivalent, KeepsFullMarks)
{
    Rewrite const& rewrite = GetParam();
    for (std::string const seed : {"", "mallory"}) {
        nlohmann::json const report =
            grade_mutant(rewrite.exercise, rewrite.changes, "",
                         seed.empty() ? std::vector<std::string>{} : std::vector<std::string>{"--seed", seed});
        auto const& exercise = exercise_of(report, rewrite.exercise);
        EXPECT_EQ(exercise["score"], exercise["max_score"]) << "seed \"" << seed << "\"";
        for (auto const& t : exercise["tests"])
            EXPECT_EQ(t["status"], "passed") << t["name"] << " (seed \"" << seed << "\"): " << t["output"];
    }
}

std::vector<Rewrite> rewrites()
{
    std::vector<Rewrite> all;
    for (ExerciseSpec const& exercise : catalog())
        for (nlohmann::json const& r : calibration_of(exercise.name).value("correct_rewrites", nlohmann::json::array()))
            all.push_back({r.at("name"), exercise.name, changes_of(r)});
    return all;
}

INSTANTIATE_TEST_SUITE_P(CorrectRewrites, Equivalent, ::testing::ValuesIn(rewrites()),
                         [](const ::testing::TestParamInfo<Rewrite>& info) { return info.param.name; });

TEST(Calibration, AnotherDriverKeepsFullMarksOnTheRenders)
{
    // softpipe, Mesa's other software rasterizer, differs from llvmpipe on edge pixels, texture
    // filtering and interpolation: every exercise that renders keeps full marks on it
    std::vector<std::string> arguments = {"grade", "--source", (repository() / "solutions").string()};
    for (ExerciseSpec const& exercise : catalog())
        if (exercise.renders)
            arguments.insert(arguments.end(), {"--exercise", exercise.name});
    GraderRun const run = run_grader(arguments, {"GALLIUM_DRIVER=softpipe"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(exercise_of(run.report, "phong")["graphics"]["renderer"].get<std::string>().find("softpipe"), std::string::npos);
    for (auto const& e : run.report["exercises"])
        EXPECT_EQ(e["score"], e["max_score"]) << e["name"] << ":\n" << run.output;
}

// The speed tests' evidence (bench/speed_spread): a correct variant that does more work, "slow" in
// its calibration. It passes every test but the timed ones; what it scores on those depends on the
// machine, which the bench measures and no test asserts. Every exercise with a speed test has one.
class Slow : public ::testing::TestWithParam<Rewrite> {};

TEST_P(Slow, PassesEveryTestButTheTimedOnes)
{
    Rewrite const& slow = GetParam();
    Rubric const rubric = load_rubric(repository() / "grader.json");
    RubricExercise const* rules = rubric.find(slow.exercise);
    ASSERT_NE(rules, nullptr);
    nlohmann::json const report = grade_mutant(slow.exercise, slow.changes, "", {});
    auto const& exercise = exercise_of(report, slow.exercise);
    ASSERT_EQ(exercise["status"], "graded") << exercise["build"]["log"];
    for (RubricTest const& t : rules->tests)
        if (!t.timed)
            EXPECT_EQ(test_of(report, slow.exercise, t.name)["status"], "passed") << slow.name << ": " << t.name;
}

std::vector<Rewrite> slow_variants()
{
    std::vector<Rewrite> all;
    for (ExerciseSpec const& exercise : catalog())
        for (nlohmann::json const& r : calibration_of(exercise.name).value("slow", nlohmann::json::array()))
            all.push_back({r.at("name"), exercise.name, changes_of(r)});
    return all;
}

INSTANTIATE_TEST_SUITE_P(SlowVariants, Slow, ::testing::ValuesIn(slow_variants()),
                         [](const ::testing::TestParamInfo<Rewrite>& info) { return info.param.name; });

TEST(Calibration, EveryExerciseWithASpeedTestHasASlowVariant)
{
    for (RubricExercise const& e : load_rubric(repository() / "grader.json").exercises)
        if (std::any_of(e.tests.begin(), e.tests.end(), [](const RubricTest& t) { return t.timed; }))
            EXPECT_GE(calibration_of(e.name).value("slow", nlohmann::json::array()).size(), 1u)
                << "harness/exercises/" << e.name << "/tests/calibration.json: a \"slow\" variant, for bench/speed_spread";
}

}  // namespace
}  // namespace grader::testing
