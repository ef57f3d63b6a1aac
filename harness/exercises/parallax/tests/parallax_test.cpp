// parallax's own tests: its seeded test, its renders' scenes, its cases as data, and its speed
// test's points for the reference's shader, a slow variant, a hopeless one and a wrong one.
#include "support/exercise_tests.hpp"
#include "support/grader_fixture.hpp"
#include "exercises/parallax/parallax_cases.hpp"
#include "cases/find_test.hpp"
#include "scenes/height_field.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <set>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::parallax::unit_tests(), "parallax_offset").cases, [](auto const& c) {
        return fmt::format("{} && {} && {}", glsl("uv", c.uv), glsl("V_tangent", c.V), glsl("height_scale", c.height_scale));
    });
}

INSTANTIATE_TEST_SUITE_P(parallax, SeededTest,
                         ::testing::Values(Seeded{.exercise = "parallax",
                                                  .test = "parallax_offset",
                                                  .function = "vec2 parallax_uv(",
                                                  .stub_answer = "vec2(0.0)",
                                                  .drawn = 3,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(parallax, PublicCases,
                         ::testing::Values(CaseList{.exercise = "parallax",
                                                    .tests = [] { return nlohmann::json(cases::parallax::unit_tests()); },
                                                    .periods = true}));

INSTANTIATE_TEST_SUITE_P(parallax, RenderScenes, ::testing::Values(Scenes{"parallax", [] {
                             std::vector<std::string> scenes;
                             for (auto const& t : cases::parallax::render_tests())
                                 scenes.push_back(fmt::format("{} {}", t.view_degrees, t.azimuth_degrees));
                             return scenes;
                         }}));

// The speed test alone (grader.json's parallax.speed, in a rubric of its own), graded several
// times: the reference's shader full marks every time (ratio about 1), the calibration's slow
// variant (the march done five times: ratio about 3.7) some of the points and not all, the march
// done sixteen times none, and a march without the interpolation (its frames wrong) none, with the
// row that is wrong, its test stopped at its first block. The ratios sit far from the bounds (2
// and 6), and CPU time does not grow with the machine's load: these hold beside busy loops and
// under ctest -j 2.
// The judge's exact visible point (steep_visible_crossing, the charts) skips the steps of its march
// that two_bumps' slope shows to be in the air: it must find the plain march's point, bit for bit,
// over views from straight on to grazing, uvs inside and outside [0, 1], every height_scale the
// cases use and more, and the test's own cases.
TEST(ParallaxTruth, TheMarchThatSkipsFindsThePlainMarchsPointBitForBit)
{
    std::mt19937 random(20261225);
    std::uniform_real_distribution<float> unit(0, 1);
    auto const same = [](glm::vec2 a, glm::vec2 b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    int compared = 0, crossings = 0;
    auto const check = [&](glm::vec2 uv, glm::vec3 V, float height_scale) {
        glm::vec2 const plain = exact_visible_uv(two_bumps, uv, V, height_scale);
        glm::vec2 const skipping = exact_visible_uv(two_bumps, uv, V, height_scale, two_bumps_steepest_slope);
        EXPECT_TRUE(same(plain, skipping))
            << fmt::format("uv ({}, {}), V ({}, {}, {}), height_scale {}: ({:.9g}, {:.9g}) plain, ({:.9g}, {:.9g}) skipping",
                           uv.x, uv.y, V.x, V.y, V.z, height_scale, plain.x, plain.y, skipping.x, skipping.y);
        ++compared;
        crossings += !same(plain, uv + height_scale * glm::vec2(V) / V.z);
    };
    for (int k = 0; k < 4000; ++k) {
        float const angle = std::acos(1 - unit(random) * 0.9995f), turn = 6.2831853f * unit(random);
        glm::vec3 const V(std::sin(angle) * std::cos(turn), std::sin(angle) * std::sin(turn), std::cos(angle));
        glm::vec2 const uv(8 * unit(random) - 4, 8 * unit(random) - 4);
        check(uv, V, k % 10 == 0 ? 0.0f : 0.3f * unit(random));
    }
    for (auto const& test : cases::parallax::unit_tests())
        for (auto const& c : test.cases)
            if (c.V.z > 0)
                check(c.uv, c.V, c.height_scale);
    // red team 44: far from the origin a float's step defeats the bound; there every step is taken
    // (each of these differed from the plain march when the march skipped there too)
    check({-1823425.88f, 0.798624635f}, {-0.676995337f, -0.734875798f, 0.0404342599f}, 0.136986345f);
    check({-53843.8164f, 0.0921093225f}, {0.972213864f, -0.110786818f, 0.206219643f}, 0.297246814f);
    check({1825509.12f, 0.079875581f}, {0.884677112f, 0.354083627f, 0.303267568f}, 0.279030859f);
    check({81757.4922f, 0.523552001f}, {-0.456320405f, 0.660897136f, 0.595807552f}, 0.295956612f);
    EXPECT_GT(crossings, 1000) << "of " << compared << ": most rays meet the relief below t = 1";
    // a view with a NaN: the plain march's answer, in its time (it skipped into a negative step before)
    glm::vec3 const odd(0.5f, std::nanf(""), 0.8f);
    glm::vec2 const plain = exact_visible_uv(two_bumps, {0.3f, 0.3f}, odd, 0.1f);
    glm::vec2 const skipping = exact_visible_uv(two_bumps, {0.3f, 0.3f}, odd, 0.1f, two_bumps_steepest_slope);
    EXPECT_TRUE(std::memcmp(&plain, &skipping, sizeof plain) == 0);
}

TEST(ParallaxSpeed, TheSpeedTestGivesTheReferenceAllASlowVariantSomeASixteenfoldMarchAndAWrongOneNone)
{
    fs::path const rubric = rubric_of_one_test("parallax", "speed");
    fs::path const slow = calibration_variant("parallax", "slow", "the_march_done_five_times");
    fs::path const sixteen = calibration_variant("parallax", "known_wrong", "the_march_done_sixteen_times");
    fs::path const wrong = calibration_variant("parallax", "known_wrong", "steep_without_interpolation");
    auto const speed_test = [&](const fs::path& source) { return graded_alone(source, "parallax", "speed", rubric); };

    double reference_seconds = 0;  // its CPU time in its blocks (8 or 21)
    for (int run = 0; run < 3; ++run) {
        nlohmann::json const t = speed_test(repository() / "solutions");
        reference_seconds = t["seconds"].get<double>();
        EXPECT_EQ(t["score"], 2.0) << t["output"];
        EXPECT_EQ(t["status"], "passed") << t["output"];
        EXPECT_NE(timed_rounds(t["output"]), TimedRounds::other)
            << "right answers: every block timed, or full marks to spare after 8\n" << t["output"];
        EXPECT_NE(t["output"].get<std::string>().find("256x256 frame of the brick plane"), std::string::npos) << t["output"];
    }
    for (int run = 0; run < 2; ++run) {
        nlohmann::json const t = speed_test(slow);
        EXPECT_EQ(timed_rounds(t["output"]), TimedRounds::all) << "between the bounds: every block timed\n" << t["output"];
        EXPECT_GT(t["score"].get<double>(), 0.0) << t["output"];
        EXPECT_LT(t["score"].get<double>(), 2.0) << t["output"];
        EXPECT_NE(t["output"].get<std::string>().find("The reference marches from t = 1 down"), std::string::npos)
            << t["output"];
    }
    nlohmann::json const hopeless = speed_test(sixteen);
    EXPECT_EQ(hopeless["score"], 0.0) << hopeless["output"];
    EXPECT_EQ(hopeless["status"], "failed") << hopeless["output"];
    // about 11 times the reference's time: past 1.5 x the bound of no marks (9) after 8 rounds, and
    // stopped there, its blocks the dearest; or, where a busy machine slowed one of the reference's
    // first 8 blocks (a block then under 9 times its), every block timed: no marks either way
    // (the rule itself: SpeedScore.ATimedTestSettlesEarlyWithoutMarksOnlyWhenEveryBlockIsFarAboveTheBoundOfNone)
    TimedRounds const rounds = timed_rounds(hopeless["output"]);
    EXPECT_TRUE(rounds == TimedRounds::settled_without_marks || rounds == TimedRounds::all) << hopeless["output"];
    nlohmann::json const wrong_frames = speed_test(wrong);
    EXPECT_EQ(wrong_frames["score"], 0.0) << wrong_frames["output"];
    // as fast as the reference, but wrong from its first blocks on: the test stopped at the first
    EXPECT_LT(wrong_frames["seconds"].get<double>(), 0.3 * reference_seconds) << wrong_frames["output"];
    for (char const* said : {"speed counts only for right frames", "steep_parallax_uv() with 32 steps", ", row ",
                             "differ from the reference's by more than 4 levels"})
        EXPECT_NE(wrong_frames["output"].get<std::string>().find(said), std::string::npos) << said << "\n"
                                                                                         << wrong_frames["output"];
    for (fs::path const& made : {rubric.parent_path(), slow, sixteen, wrong})
        fs::remove_all(made);
}

}  // namespace
}  // namespace grader::testing
