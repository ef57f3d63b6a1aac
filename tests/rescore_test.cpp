// A change of points re-scores the stored reports (batch/rescore.hpp); any other change of
// grader.json runs the grading again.
#include "batch/rescore.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace grader {
namespace {

namespace fs = std::filesystem;

nlohmann::json a_rubric()
{
    return nlohmann::json::parse(R"({
      "course": "a course",
      "exercises": {
        "bresenham": {
          "description": "lines",
          "tests": {
            "single_pixel": { "points": 2, "description": "one pixel" },
            "speed": { "points": 4, "speed": { "full_marks_at": 2.0, "zero_marks_at": 6.0 } }
          }
        }
      }
    })");
}

fs::path written(const nlohmann::json& rubric, const std::string& name)
{
    fs::path const path = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".json");
    std::ofstream(path) << rubric.dump(2);
    return path;
}

std::string key_of(const nlohmann::json& rubric)
{
    fs::path const file = written(rubric, "rubric");
    std::string const key = rubric_run_key(file);
    fs::remove(file);
    return key;
}

TEST(Rescore, OnlyPointsDescriptionsVisibilityAndTheTitleLeaveTheRunKey)
{
    std::string const key = key_of(a_rubric());
    nlohmann::json scoring = a_rubric();
    scoring["course"] = "another title";
    scoring["similarity"] = {{"report_above", 0.4}};  // what the similarity report flags
    scoring["exercises"]["bresenham"]["description"] = "other words";
    scoring["exercises"]["bresenham"]["visibility"] = "hidden";
    scoring["exercises"]["bresenham"]["tests"]["single_pixel"]["points"] = 7;
    scoring["exercises"]["bresenham"]["tests"]["single_pixel"]["visibility"] = "after_due_date";
    scoring["exercises"]["bresenham"]["tests"]["speed"]["description"] = "now described";
    EXPECT_EQ(key_of(scoring), key);

    // what changes a test's outcome or fraction: graded again
    nlohmann::json tolerance = a_rubric();
    tolerance["exercises"]["bresenham"]["tests"]["single_pixel"]["tolerance"] = 0.1;
    nlohmann::json speed = a_rubric();
    speed["exercises"]["bresenham"]["tests"]["speed"]["speed"]["full_marks_at"] = 3.0;
    nlohmann::json limits = a_rubric();
    limits["exercises"]["bresenham"]["limits"] = {{"time_s", 2}};
    nlohmann::json added = a_rubric();
    added["exercises"]["bresenham"]["tests"]["diagonals"] = {{"points", 1}};
    for (nlohmann::json const& other : {tolerance, speed, limits, added})
        EXPECT_NE(key_of(other), key) << other.dump();

    // the tests in another order run in another order (a program with state, or one stopped after
    // two timeouts, answers differently): red team 20
    fs::path const reordered = written(nlohmann::json::object(), "reordered");
    std::ofstream(reordered) << R"({"course": "a course", "exercises": {"bresenham": {"description": "lines", "tests": {
        "speed": { "points": 4, "speed": { "full_marks_at": 2.0, "zero_marks_at": 6.0 } },
        "single_pixel": { "points": 2, "description": "one pixel" } }}}})";
    EXPECT_NE(rubric_run_key(reordered), key);
    fs::remove(reordered);
}

Report a_report()
{
    Report report;
    ExerciseResult e;
    e.name = "bresenham";
    e.tests = {TestResult{"single_pixel", 2, 2, Status::passed, "", Visibility::visible, 0, std::nullopt},
               TestResult{"speed", 1, 4, Status::failed, "3.5 times slower", Visibility::visible, 0, std::nullopt}};
    e.score = 3;
    e.max_score = 6;
    report.exercises = {e};
    report.score = 3;
    report.max_score = 6;
    return report;
}

Rubric rubric_with(double single_pixel, double speed, Visibility visibility = Visibility::visible)
{
    Rubric rubric;
    rubric.path = "new.json";
    rubric.exercises = {RubricExercise{"bresenham", {}, {}}};
    rubric.exercises[0].tests = {RubricTest{.name = "single_pixel", .points = single_pixel, .visibility = visibility},
                                 RubricTest{.name = "speed", .points = speed}};
    return rubric;
}

TEST(Rescore, EachTestKeepsItsFractionOfItsNewPoints)
{
    std::optional<Report> const rescored = rescore(a_report(), rubric_with(5, 8, Visibility::hidden));
    ASSERT_TRUE(rescored);
    ExerciseResult const& e = rescored->exercises[0];
    EXPECT_EQ(e.tests[0].score, 5);
    EXPECT_EQ(e.tests[0].max_score, 5);
    EXPECT_EQ(e.tests[0].visibility, Visibility::hidden);
    EXPECT_EQ(e.tests[1].score, 2) << "a quarter of the speed test's points, as before";
    EXPECT_EQ(e.tests[1].max_score, 8);
    EXPECT_EQ(e.tests[1].output, "3.5 times slower");
    EXPECT_EQ(e.score, 7);
    EXPECT_EQ(e.max_score, 13);
    EXPECT_EQ(rescored->score, 7);
    EXPECT_EQ(rescored->max_score, 13);
    EXPECT_EQ(rescored->rubric, "new.json");
}

TEST(Rescore, WhatWasNotKeptIsGradedAgain)
{
    Report no_points = a_report();
    no_points.exercises[0].tests[1].score = no_points.exercises[0].tests[1].max_score = 0;
    EXPECT_FALSE(rescore(no_points, rubric_with(2, 4))) << "its fraction was not kept at 0 points";
    EXPECT_TRUE(rescore(no_points, rubric_with(2, 0))) << "0 points before and after: nothing to know";

    Rubric renamed = rubric_with(2, 4);
    renamed.exercises[0].tests[1].name = "speedy";
    EXPECT_FALSE(rescore(a_report(), renamed));
    Rubric fewer = rubric_with(2, 4);
    fewer.exercises[0].tests.pop_back();
    EXPECT_FALSE(rescore(a_report(), fewer));
    Rubric other = rubric_with(2, 4);
    other.exercises[0].name = "scanline";
    EXPECT_FALSE(rescore(a_report(), other));
}

}  // namespace
}  // namespace grader
