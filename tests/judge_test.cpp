// The judges on hand-made values: what breaks a property fails, with a message that shows it.
#include "catalog/catalog.hpp"
#include "judge/verdict.hpp"
#include "judge/replayed_renders.hpp"
#include "images/compare_images.hpp"
#include "judge/raster_picture.hpp"
#include "judge/show.hpp"
#include "judge/speed_score.hpp"
#include "judge/judge_exercise.hpp"

#include "exercises/bresenham/bresenham_cases.hpp"
#include "cases/find_test.hpp"

#include <gtest/gtest.h>

#include <climits>

namespace grader {
namespace {

using glm::ivec2;

json pixels(const std::vector<ivec2>& p) { return encode(p); }

Verdict judge_one_line(const std::vector<ivec2>& got, const std::vector<ivec2>& reference)
{
    // first_octant case 0 is the line (0,0) -> (10,3): the judge reads the input from the cases
    Values student, expected;
    auto const& lines = cases::find_test(cases::bresenham::tests(), "first_octant").lines;
    for (int k = 0; k < int(lines.size()); ++k) {
        student[k] = pixels(k == 0 ? got : reference);  // only case 0 differs
        expected[k] = pixels(reference);
    }
    std::string const test = "first_octant";
    // the reference must itself pass for the other cases: give each its ideal rounding
    for (int k = 1; k < int(lines.size()); ++k) {
        std::vector<ivec2> ideal;
        ivec2 const d = lines[k].p1 - lines[k].p0;
        for (int x = 0; x <= d.x; ++x)
            ideal.push_back(lines[k].p0 + ivec2(x, int(std::floor(x * double(d.y) / d.x + 0.5))));
        student[k] = expected[k] = pixels(ideal);
    }
    return find_exercise("bresenham")->judge(JudgeInput{test, student, expected, std::nullopt});
}

std::vector<ivec2> line_10_3()
{
    return {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 1}, {5, 2}, {6, 2}, {7, 2}, {8, 2}, {9, 3}, {10, 3}};
}

TEST(Show, MinusZeroReadsAsZeroAndNegativeNumbersKeepTheirSign)
{
    EXPECT_EQ(show(-0.0f), "0");
    EXPECT_EQ(show(-0.5f), "-0.5");
    EXPECT_EQ(show(glm::vec3(-0.0f, 1.0f, -2.0f)), "(0, 1, -2)");
    glm::mat3 m(1.0f);
    m[2][0] = -0.0f;
    m[0][2] = -0.25f;
    std::string const rows = show(m, "");
    EXPECT_EQ(rows.find("-0 "), std::string::npos) << rows;
    EXPECT_NE(rows.find("-0.25"), std::string::npos) << rows;
}

TEST(BresenhamJudge, AcceptsTheIdealLine)
{
    // ideal y = 0.3 x: 0 0.3 0.6 0.9 1.2 1.5 1.8 2.1 2.4 2.7 3 -> 0 0 1 1 1 (1 or 2) 2 2 2 3 3
    Verdict const v = judge_one_line(line_10_3(), line_10_3());
    EXPECT_TRUE(v.passed) << v.output;
}

TEST(BresenhamJudge, AcceptsTheOtherTieBreak)
{
    std::vector<ivec2> tie = line_10_3();
    tie[5] = {5, 1};  // y = 1.5: either 1 or 2 is at distance 1/2
    std::vector<ivec2> other = line_10_3();
    other[5] = {5, 2};
    Verdict const v = judge_one_line(tie, other);
    EXPECT_TRUE(v.passed) << v.output;
}

TEST(BresenhamJudge, RejectsEachBrokenProperty)
{
    struct Broken {
        std::string what;
        std::vector<ivec2> pixels;
        std::string message;
    };
    std::vector<ivec2> far = line_10_3();
    far[4] = {4, 2};  // the ideal y is 1.2
    std::vector<ivec2> gap = line_10_3();
    gap.erase(gap.begin() + 4);
    gap.insert(gap.begin() + 6, ivec2(6, 2));
    std::vector<ivec2> reversed = line_10_3();
    std::reverse(reversed.begin(), reversed.end());
    std::vector<ivec2> short_line = line_10_3();
    short_line.pop_back();
    for (Broken const& b : std::vector<Broken>{
             {"too far from the line", far, "is 0.8 from the ideal line along y"},
             {"a gap", gap, "each step must move one pixel along the major axis"},
             {"reversed", reversed, "the first pixel is (10, 3), not p0"},
             {"missing its last pixel", short_line, "10 pixels, expected 11"},
             {"empty", {}, "0 pixels, expected 11"},
         }) {
        Verdict const v = judge_one_line(b.pixels, line_10_3());
        EXPECT_FALSE(v.passed) << b.what;
        EXPECT_NE(v.output.find(b.message), std::string::npos) << b.what << ":\n" << v.output;
        EXPECT_NE(v.output.find("bresenham(p0=(0, 0), p1=(10, 3))"), std::string::npos) << v.output;
    }
}

TEST(RasterPicture, MarksMissingExtraAndWrongPixels)
{
    PixelSet const expected = {{0, 0}, {1, 0}, {1, 1}};
    PixelSet const obtained = {{0, 0}, {1, 1}, {2, 1}};
    std::string const picture = raster_picture(expected, obtained, {{1, 1}});
    EXPECT_EQ(picture,
              "    x = 0 .. 2\n"
              "0 | #?.\n"
              "1 | .~!\n"
              "    # expected and drawn  ? MISSING  ! EXTRA  ~ WRONG DATA\n");
    EXPECT_EQ(raster_picture({{0, 0}}, {{100, 0}}), "") << "too wide to read";
}

TEST(RasterPicture, PixelsAtTheEndsOfTheIntegersNeitherOverflowNorHang)
{
    EXPECT_EQ(raster_picture({{0, 0}}, {{INT_MIN, 0}, {INT_MAX, 0}}), "") << "2^32 wide: too wide to read";
    EXPECT_EQ(raster_picture({{0, INT_MIN}}, {{0, INT_MAX}}), "");
    std::string const edge = raster_picture({{INT_MAX - 1, INT_MAX}}, {{INT_MAX, INT_MAX}});
    EXPECT_NE(edge.find("| ?!"), std::string::npos) << edge;
}

// Under a seed: an image nearer the public scene's reference than this scene's scores nothing,
// however near this scene's it is (red team 13: a replayed image kept up to 1.13 points where the
// moved scene changed 0.44 % of the pixels). An honest image, and one from another driver, keep theirs.
TEST(ReplayedRenders, AnImageNearerThePublicScenesScoresNothing)
{
    auto const image = [](int changed_from, int changed_to, std::uint8_t value) {
        Image i{64, 64, std::vector<std::uint8_t>(64 * 64 * 4, 100)};
        for (int k = changed_from; k < changed_to; ++k)
            i.rgba[std::size_t(k) * 4] = value;
        return i;
    };
    Image const public_image = image(0, 0, 0), this_scene = image(0, 20, 200);  // 20 pixels moved: 0.49 %
    RubricExercise rubric{"uv_grid", {}, {RubricTest{"render_cylinder", 1}}};
    ReferenceObservations public_references;
    public_references["render_cylinder"].values[0] = encode(public_image);
    auto const judged = [&](const Image& student) {
        std::vector<TestResult> results(1);
        results[0].name = "render_cylinder";
        ImageComparison const c = compare_images(student, this_scene, ImageTolerance{});
        results[0].score = c.score, results[0].max_score = 1, results[0].status = c.score >= 1 ? Status::passed : Status::failed;
        results[0].render = RenderOutcome{c, student, this_scene};
        refuse_public_renders(results, public_references, rubric);
        return results[0];
    };
    TestResult const replayed = judged(public_image);
    EXPECT_GT(compare_images(public_image, this_scene, ImageTolerance{}).score, 0.5) << "the partial credit it had";
    EXPECT_EQ(replayed.score, 0);
    EXPECT_EQ(replayed.status, Status::failed);
    EXPECT_NE(replayed.output.find("this is the public scene's image"), std::string::npos) << replayed.output;

    EXPECT_EQ(judged(this_scene).score, 1) << "the honest image";
    Image another_driver = this_scene;
    for (int k = 2000; k < 2010; ++k)
        another_driver.rgba[std::size_t(k) * 4] = 0;  // 10 edge pixels of its own
    EXPECT_GT(judged(another_driver).score, 0.5) << "another driver's";
    Image half_replayed = public_image;  // the public image and half of the scene's change
    for (int k = 0; k < 10; ++k)
        half_replayed.rgba[std::size_t(k) * 4] = 200;
    EXPECT_GT(judged(half_replayed).score, 0) << "as near one as the other: judged on its likeness";

    public_references["render_cylinder"].values[0] = encode(this_scene);  // a move that changed nothing
    EXPECT_EQ(judged(this_scene).score, 1);
}

// A speed test whose blocks time two functions (normals'): each kind's fastest block, added up.
TEST(SpeedScore, BlocksOfTwoKindsAddEachKindsFastestBlock)
{
    std::vector<TimedBlock> blocks;
    for (int k = 0; k < 10; ++k) {
        TimedBlock block;
        block.seed = std::uint64_t(k);
        block.count = 256;
        bool const ring = k & 1;
        block.reference_seconds = ring ? 0.006 : 0.004;
        block.student_seconds = ring ? 0.025 + 0.001 * k : 0.004;  // the rings over four times slower, noise on top
        blocks.push_back(block);
    }
    std::map<std::string, double> ratios;
    Verdict const verdict = score_speed(
        blocks, SpeedBounds{2, 6}, "rows", [](const TimedBlock& b) { return b.seed & 1 ? "one_ring" : "vertex_normals"; },
        &ratios);
    EXPECT_NEAR(ratios["one_ring"], 0.030 / 0.006, 1e-9);  // its usual block (of 5, none left out), over its fastest's 26 / 6
    EXPECT_NEAR(ratios["vertex_normals"], 1, 1e-9);
    EXPECT_FALSE(verdict.passed);
    EXPECT_DOUBLE_EQ(*verdict.fraction, 0.65) << verdict.output;  // (4 + 30) / (4 + 6) = 3.4, over (4 + 26) / (4 + 6)
    EXPECT_NE(verdict.output.find("one_ring: yours 26.00 ms of CPU time in your fastest of 5 blocks (30.00 usually)"),
              std::string::npos) << verdict.output;
    EXPECT_NE(verdict.output.find("together ratio 3.40, the larger of the fastest blocks' 3.00 and the usual blocks' 3.40"),
              std::string::npos) << verdict.output;
    EXPECT_NE(verdict.output.find("(the mean of each program's blocks)"), std::string::npos)
        << "5 of each kind: none left out\n" << verdict.output;
}

// Code that is fast in a few blocks alone, chosen by what it was given (red team 24: a shader fast
// where height_scale < 0.074 and 11 times slower elsewhere had full marks by the fastest blocks):
// the usual block times it. A program as fast as the reference whose slowest two blocks a busy
// machine slowed three times keeps its full marks.
TEST(SpeedScore, CodeFastInAFewBlocksIsTimedByTheOthers)
{
    auto const verdict_of = [](auto student_seconds) {
        std::vector<TimedBlock> blocks;
        for (int k = 0; k < 21; ++k) {
            TimedBlock block;
            block.seed = std::uint64_t(k);
            block.count = 256;
            block.reference_seconds = 0.004;
            block.student_seconds = student_seconds(k);
            blocks.push_back(block);
        }
        return score_speed(blocks, SpeedBounds{2, 6}, "frames");
    };
    Verdict const chosen = verdict_of([](int k) { return k % 4 == 0 ? 0.004 : 0.044; });  // fast in 6 of 21
    EXPECT_EQ(*chosen.fraction, 0) << chosen.output;
    EXPECT_GT(*chosen.speed_ratio, 6) << chosen.output;
    EXPECT_NE(chosen.output.find("the larger of the fastest blocks' 1.00 and the usual blocks'"), std::string::npos)
        << chosen.output;
    EXPECT_NE(chosen.output.find("(the mean of each program's blocks but its slowest tenth)"), std::string::npos)
        << chosen.output;
    Verdict const disturbed = verdict_of([](int k) { return k == 3 || k == 17 ? 0.012 : 0.004; });
    EXPECT_EQ(*disturbed.fraction, 1) << disturbed.output;
    EXPECT_NEAR(*disturbed.speed_ratio, 1, 1e-9) << disturbed.output;
}

// A speed test stops at its 8th block when those blocks' ratio, as the exercise's judge computes
// it (normals: each function's blocks apart, added up), is at most 3/4 of full marks' bound: a
// slow function among fast ones, a ratio near the bound, or blocks the student's program
// disturbed (its CPU used while the reference's ran) are timed in all the rounds.
// Eight blocks of normals' speed test, each function's at its ratio to the reference's; the first
// `disturbed` ones with the student's program busy while the reference's block ran.
std::vector<TimedBlock> normals_blocks(double vertex_normals_ratio, double one_ring_ratio, int disturbed = 0)
{
    std::vector<TimedBlock> blocks;
    for (int k = 0; k < 8; ++k) {
        TimedBlock block;
        block.seed = std::uint64_t(2 * k + (k & 1));  // the lowest bit: one_ring's blocks, every other one
        block.count = 256;
        block.reference_seconds = k & 1 ? 0.006 : 0.004;
        block.student_seconds = block.reference_seconds * (k & 1 ? one_ring_ratio : vertex_normals_ratio);
        block.student_idle_seconds = k < disturbed ? 0.001 : 0;
        block.sample[0] = "not a row at all";  // each block's answers were checked as it came: not again
        blocks.push_back(block);
    }
    return blocks;
}

// A speed test's refusals end their line, as its scores do: an exercise's note follows on the next
// (red team 46: "...so the test scores nothingThe time is that of your rasterize()...").
TEST(SpeedScore, ARefusalEndsItsLineForTheExercisesNote)
{
    std::vector<TimedBlock> const disturbed = normals_blocks(1.0, 1.0, 8);
    Verdict const refused = score_speed(disturbed, SpeedBounds{2, 6}, "rows");
    EXPECT_FALSE(refused.passed);
    ASSERT_NE(refused.output.find("the times cannot be compared"), std::string::npos) << refused.output;
    EXPECT_EQ(refused.output.back(), '\n') << refused.output;
    Verdict const none = score_speed({}, SpeedBounds{2, 6}, "rows");
    EXPECT_EQ(none.output, "no block was timed\n");
}

RubricTest speed_test_of_bounds(double full_marks_at, double zero_marks_at)
{
    RubricTest test;
    test.name = "speed";
    test.speed = SpeedBounds{full_marks_at, zero_marks_at};
    return test;
}

TEST(SpeedScore, ATimedTestSettlesEarlyOnlyFarBelowTheBoundOfFullMarks)
{
    ExerciseSpec const* normals = find_exercise("normals");
    ASSERT_TRUE(normals);
    RubricTest test = speed_test_of_bounds(2, 6);
    auto const settles = [&](double vertex_normals_ratio, double one_ring_ratio, int disturbed = 0) {
        return timed_blocks_earn_full_marks(*normals, test, normals_blocks(vertex_normals_ratio, one_ring_ratio, disturbed));
    };
    EXPECT_TRUE(settles(1.0, 1.0));
    EXPECT_TRUE(settles(1.45, 1.45));
    EXPECT_FALSE(settles(1.55, 1.55));
    EXPECT_FALSE(settles(1.0, 2.1)) << "(4 + 12.6) / (4 + 6) = 1.66: the rings slow";
    EXPECT_TRUE(settles(1.0, 1.8)) << "(4 + 10.8) / (4 + 6) = 1.48";
    EXPECT_TRUE(settles(1.0, 1.0, 2)) << "two disturbed blocks of eight are left out";
    EXPECT_FALSE(settles(1.0, 1.0, 3)) << "three: the times cannot be compared";
    test.speed.full_marks_at = 1.2;  // the rubric's bound, not a constant
    EXPECT_FALSE(settles(1.0, 1.0));
    EXPECT_TRUE(settles(0.85, 0.85));
}

// ... and every block far above the bound of no marks: at least 1.5 x zero_marks_at times the
// reference's block of its round. One slow block among fast ones is not the program's speed.
TEST(SpeedScore, ATimedTestSettlesEarlyWithoutMarksOnlyWhenEveryBlockIsFarAboveTheBoundOfNone)
{
    RubricTest test = speed_test_of_bounds(2, 6);
    auto const none = [&](double a, double b) { return timed_blocks_earn_no_marks(test, normals_blocks(a, b)); };
    EXPECT_TRUE(none(9.5, 9.5));
    EXPECT_TRUE(none(20, 20));
    EXPECT_FALSE(none(8.5, 8.5)) << "past the bound of 6, not by half again: timed in all rounds";
    EXPECT_FALSE(none(1.0, 1.0));
    EXPECT_FALSE(none(1.0, 14.0)) << "vertex_normals as fast as the reference's";
    EXPECT_FALSE(timed_blocks_earn_no_marks(test, {})) << "no block, no ratio";
    // red team 44: one block 66 times the reference's among blocks as fast as it, or half the blocks slow
    std::vector<TimedBlock> hiccup = normals_blocks(1.0, 1.0);
    hiccup[5].student_seconds = 66 * hiccup[5].reference_seconds;
    EXPECT_FALSE(timed_blocks_earn_no_marks(test, hiccup));
    std::vector<TimedBlock> half = normals_blocks(20, 1.0);
    EXPECT_FALSE(timed_blocks_earn_no_marks(test, half));
    std::vector<TimedBlock> reference_unknown = normals_blocks(20, 20);
    reference_unknown[2].reference_seconds = 0;
    EXPECT_FALSE(timed_blocks_earn_no_marks(test, reference_unknown));
    test.speed.zero_marks_at = 4;  // the rubric's bound, not a constant
    EXPECT_TRUE(none(6.5, 6.5));
    EXPECT_FALSE(none(5.5, 5.5));
}

// normals' note on a block its program did not finish: which function, on what, and why so slow.
TEST(SpeedScore, NormalsNamesTheFunctionOfABlockThatTimedOut)
{
    ExerciseSpec const* normals = find_exercise("normals");
    ASSERT_TRUE(normals && normals->unfinished_block);
    TimedBlock block;
    block.seed = 0x1235;  // odd: one_ring's
    block.count = 256;
    block.student_seconds = 1;
    block.reference_seconds = 0.005;
    std::string const note = normals->unfinished_block("speed", block);
    for (char const* said : {"The block timed one_ring on a height field of 65536 vertices and 130050 triangles",
                             "the reference's takes 5.0 ms", "over 200x", "is quadratic", "in one pass over the triangles"})
        EXPECT_NE(note.find(said), std::string::npos) << said << "\n" << note;
    block.seed = 0x1234;
    EXPECT_NE(normals->unfinished_block("speed", block).find("The block timed vertex_normals"), std::string::npos);
}

// scanline's note on a block its program did not finish: what it drew, that the time includes the
// student's own bresenham() and barycentric(), and what is that slow.
TEST(SpeedScore, ScanlineSaysWhatABlockThatTimedOutDrewAndTimed)
{
    ExerciseSpec const* scanline = find_exercise("scanline");
    ASSERT_TRUE(scanline && scanline->unfinished_block);
    TimedBlock block;
    block.seed = 0x1234;
    block.count = 256;
    block.student_seconds = 1;
    block.reference_seconds = 0.008;
    std::string const note = scanline->unfinished_block("speed", block);
    for (char const* said : {"The block was rasterize() of 256 triangles", "on a 512x512 canvas",
                             "the reference's takes 8.0 ms", "over 125x", "your own bresenham() and barycentric()",
                             "every pixel of the canvas for every triangle", "fill only each span"})
        EXPECT_NE(note.find(said), std::string::npos) << said << "\n" << note;
    EXPECT_EQ(scanline->unfinished_block("fill", block), "");
}

}  // namespace
}  // namespace grader
