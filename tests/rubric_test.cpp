// grader.json is validated at load: every mistake is an error naming the file and the key path.
#include "catalog/catalog.hpp"
#include "rubric/rubric.hpp"

#include <gtest/gtest.h>

namespace grader {
namespace {

std::string error_of(const std::string& text)
{
    try {
        parse_rubric(text, "grader.json");
    } catch (RubricError const& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(Rubric, AValidRubricLoadsWithDefaultsAndOverrides)
{
    Rubric const rubric = parse_rubric(R"({
        "limits": {"time_s": 3},
        "exercises": {
            "bresenham": {"limits": {"memory_mb": 64}, "visibility": "after_due_date",
                          "tests": {"single_pixel": {"points": 2}, "all_octants": {"points": 5, "visibility": "hidden"}}},
            "matrices": {"tests": {"to_ndc": {"points": 1.5, "tolerance": 1e-3, "description": "d"}}}
        }})", "grader.json");
    ASSERT_EQ(rubric.exercises.size(), 2u);
    RubricExercise const& bresenham = rubric.exercises[0];
    EXPECT_EQ(bresenham.name, "bresenham");  // the order of the file is kept
    EXPECT_EQ(bresenham.limits.time_s, 3);
    EXPECT_EQ(bresenham.limits.memory_mb, 64);
    EXPECT_EQ(bresenham.limits.output_kb, Limits{}.output_kb);
    EXPECT_EQ(bresenham.tests[0].visibility, Visibility::after_due_date);
    EXPECT_EQ(bresenham.tests[1].visibility, Visibility::hidden);
    EXPECT_EQ(bresenham.max_score(), 7);
    EXPECT_EQ(rubric.exercises[1].limits.memory_mb, Limits{}.memory_mb);
    EXPECT_EQ(*rubric.exercises[1].tests[0].tolerance, 1e-3);
    EXPECT_EQ(rubric.max_score(), 8.5);
}

TEST(Rubric, ImageTolerancesComeFromTheExerciseOrTheTest)
{
    Rubric const rubric = parse_rubric(R"({"exercises": {"phong": {
        "image": {"pixel_threshold": 6, "zero_marks_above": 0.05},
        "tests": {"render_flat": {"points": 1}, "render_toon": {"points": 1, "image": {"blob_cap": 0}}}}}})", "grader.json");
    ImageTolerance const& flat = rubric.exercises[0].tests[0].image;
    ImageTolerance const& toon = rubric.exercises[0].tests[1].image;
    EXPECT_EQ(flat.pixel_threshold, 6);
    EXPECT_EQ(flat.zero_marks_above, 0.05);
    EXPECT_EQ(flat.full_marks_below, ImageTolerance{}.full_marks_below);
    EXPECT_EQ(toon.pixel_threshold, 6);
    EXPECT_EQ(toon.blob_cap, 0);
}

TEST(Rubric, ASpeedTestMayBoundItsBlocksBelowTheExercisesLimit)
{
    Rubric const rubric = parse_rubric(R"({"exercises": {"normals": {"limits": {"time_s": 10}, "tests": {
        "speed": {"points": 2, "speed": {"full_marks_at": 2, "zero_marks_at": 6, "block_time_s": 1}},
        "tetrahedron": {"points": 1}}}}})", "grader.json");
    RubricTest const& speed = rubric.exercises[0].tests[0];
    EXPECT_TRUE(speed.timed);
    ASSERT_TRUE(speed.speed.block_time_s);
    EXPECT_EQ(*speed.speed.block_time_s, 1);
    EXPECT_FALSE(rubric.exercises[0].tests[1].speed.block_time_s);  // the exercise's time_s then
    EXPECT_EQ(error_of(R"({"exercises": {"normals": {"tests": {"speed": {"points": 2, "speed": {"block_time_s": 0}}}}}})"),
              "grader.json: exercises.normals.tests.speed.speed.block_time_s: must be at least 0.01, found 0");
}

TEST(Rubric, TheCommittedRubricLoads)
{
    Rubric const rubric = load_rubric(GRADER_TEST_REPOSITORY "/grader.json");
    EXPECT_GE(rubric.max_score(), 134);
    EXPECT_EQ(rubric.exercises.size(), catalog().size()) << "every exercise of the harness is graded";
}

TEST(Rubric, SyntaxErrorsGiveLineAndColumn)
{
    std::string const message = error_of("{\n  \"exercises\": {\n    \"bresenham\": ,\n  }\n}");
    EXPECT_EQ(message.rfind("grader.json:3:18: syntax error", 0), 0u) << message;
}

TEST(Rubric, EveryMistakeNamesItsKeyPath)
{
    struct Case {
        std::string text, message;
    };
    for (Case const& c : std::vector<Case>{
             {R"({"exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1}}}}, "exercise": {}})",
              "grader.json: exercise: unknown key; allowed here: course, description, limits, similarity, exercises"},
             {R"({})", "grader.json: missing key \"exercises\""},
             {R"({"similarity": {"report_above": 0}, "exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1}}}}})",
              "grader.json: similarity.report_above: must be greater than 0"},
             {R"({"similarity": {"above": 0.5}, "exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1}}}}})",
              "grader.json: similarity.above: unknown key; allowed here: report_above"},
             {R"({"exercises": []})", "grader.json: exercises: expected an object, found an array"},
             {R"({"exercises": {}})", "grader.json: exercises: no exercise"},
             {R"({"exercises": {"shading": {"tests": {}}}})", "grader.json: exercises.shading: unknown exercise; the harness has barycentric"},
             {R"({"exercises": {"phong": {"tests": {"render_phong": {"points": 1, "image": {"full_marks_below": 0.1, "zero_marks_above": 0.05}}}}}})",
              "grader.json: exercises.phong.tests.render_phong.image.full_marks_below: must be less than zero_marks_above"},
             {R"({"exercises": {"phong": {"tests": {"render_phong": {"points": 1, "image": {"threshold": 4}}}}}})",
              "grader.json: exercises.phong.tests.render_phong.image.threshold: unknown key; allowed here: pixel_threshold"},
             {R"({"exercises": {"bresenham": {}}})", "grader.json: exercises.bresenham: missing key \"tests\""},
             {R"({"exercises": {"bresenham": {"tests": {}}}})", "grader.json: exercises.bresenham.tests: no test: name at least one of single_pixel"},
             {R"({"exercises": {"bresenham": {"tests": {"octants": {"points": 1}}}}})",
              "grader.json: exercises.bresenham.tests.octants: unknown test; bresenham has single_pixel"},
             {R"({"exercises": {"bresenham": {"tests": {"single_pixel": {}}}}})",
              "grader.json: exercises.bresenham.tests.single_pixel: missing key \"points\""},
             {R"({"exercises": {"bresenham": {"tests": {"single_pixel": {"points": -1}}}}})",
              "grader.json: exercises.bresenham.tests.single_pixel.points: must be at least 0"},
             {R"({"exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1, "tolerance": 0}}}}})",
              "grader.json: exercises.bresenham.tests.single_pixel.tolerance: must be greater than 0"},
             {R"({"exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1, "visibility": "secret"}}}}})",
              "grader.json: exercises.bresenham.tests.single_pixel.visibility: unknown visibility \"secret\""},
             {R"({"exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1, "pionts": 1}}}}})",
              "grader.json: exercises.bresenham.tests.single_pixel.pionts: unknown key"},
             {R"({"limits": {"time_s": "fast"}, "exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1}}}}})",
              "grader.json: limits.time_s: expected a number, found a string \"fast\""},
             {R"({"exercises": {"bresenham": {"limits": {"memory_mb": 1}, "tests": {"single_pixel": {"points": 1}}}}})",
              "grader.json: exercises.bresenham.limits.memory_mb: must be at least 16"},
             {R"({"exercises": {"bresenham": {"tests": {"single_pixel": 2}}}})",
              "grader.json: exercises.bresenham.tests.single_pixel: expected an object, found a number"},
             // every number within a range that makes sense, said in the error
             {R"({"limits": {"time_s": 1e308}, "exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1}}}}})",
              "grader.json: limits.time_s: must be at most 600, found 1e+308"},
             {R"({"limits": {"memory_mb": 1e18}, "exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1}}}}})",
              "grader.json: limits.memory_mb: must be at most 65536"},
             {R"({"limits": {"output_kb": 1e15}, "exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1}}}}})",
              "grader.json: limits.output_kb: must be at most 1048576"},
             {R"({"exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1e308}}}}})",
              "grader.json: exercises.bresenham.tests.single_pixel.points: must be at most 1000"},
             {R"({"exercises": {"phong": {"tests": {"render_phong": {"points": 1, "image": {"pixel_threshold": 300}}}}}})",
              "grader.json: exercises.phong.tests.render_phong.image.pixel_threshold: must be at most 255"},
             // a key given twice: JSON would keep the last without a word
             {R"({"exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1, "points": 5}}}}})",
              "grader.json: exercises.bresenham.tests.single_pixel.points: given twice"},
             {R"({"limits": {}, "exercises": {"bresenham": {"tests": {"single_pixel": {"points": 1}}}}, "limits": {}})",
              "grader.json: limits: given twice"},
         }) {
        std::string const message = error_of(c.text);
        EXPECT_EQ(message.rfind(c.message, 0), 0u) << "for " << c.text << "\n got: " << message;
    }
}

TEST(Rubric, AMissingFileIsAnError)
{
    EXPECT_THROW(load_rubric("/nonexistent/grader.json"), RubricError);
}

TEST(Rubric, OnlyAFileOfASaneSizeIsRead)
{
    for (char const* not_a_file : {"/dev/zero", "/tmp"}) {
        try {
            load_rubric(not_a_file);
            ADD_FAILURE() << not_a_file << " was read as a rubric";
        } catch (RubricError const& e) {
            EXPECT_NE(std::string(e.what()).find("not a file"), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace grader
