// The class's speed against accuracy (batch/class_speed_chart.hpp), from a summary.json made here:
// each student where their accuracy and ratio put them, the corners counted, the untimed apart,
// and the pseudonymous page without a name or a link.
#include "batch/class_speed_chart.hpp"

#include <gtest/gtest.h>

namespace grader {
namespace {

using json = nlohmann::json;

std::size_t count_of(const std::string& text, const std::string& part)
{
    std::size_t n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size()))
        ++n;
    return n;
}

// bresenham: 20 points, 2 of them its speed test's (full marks up to 2x, none from 6x)
json student(const std::string& name, double score_without_speed, json ratio, double speed_score)
{
    json speed = {{"speed", {{"ratio", ratio}, {"score", speed_score}, {"max_score", 2}, {"full_marks_at", 2.0},
                             {"zero_marks_at", 6.0}}}};
    return {{"student", name},
            {"exercises", {{"bresenham", {{"score", score_without_speed + speed_score}, {"max_score", 22}, {"tests", json::object()},
                                          {"speed", speed}}}}}};
}

json a_class()
{
    return {{"students", json::array({student("alice_right_fast", 20, 1.1, 2), student("bob_right_slow", 20, 4.0, 1),
                                      student("carol_wrong_fast", 5, 0.9, 2), student("dave_not_timed", 0, nullptr, 0),
                                      {{"student", "erin_not_graded"}}})}};
}

TEST(ClassSpeedChart, EachStudentIsAPointWhereTheirAccuracyAndRatioPutThem)
{
    std::string const page = class_speed_page(a_class(), false);
    EXPECT_NE(page.find("<h2>bresenham.speed</h2>"), std::string::npos);
    EXPECT_NE(page.find("data-points=\"4\""), std::string::npos) << "erin has no exercises: no point";
    EXPECT_NE(page.find("3 timed; 1 not timed"), std::string::npos);
    EXPECT_NE(page.find("and fast (within the full-marks bound): 1; right and slow: 1; fast and wrong: 1."), std::string::npos);
    EXPECT_NE(page.find("<title>alice_right_fast: accuracy 100 %, ratio 1.1, speed 100 % of its points</title>"),
              std::string::npos);
    EXPECT_NE(page.find("<title>carol_wrong_fast: accuracy 25 %, ratio 0.90, speed 100 % of its points</title>"),
              std::string::npos);
    EXPECT_NE(page.find("<title>dave_not_timed: accuracy 0 %, not timed"), std::string::npos);
    EXPECT_NE(page.find("href=\"students/alice_right_fast/index.html\""), std::string::npos);
    EXPECT_NE(page.find("full marks (2x)"), std::string::npos);
    EXPECT_NE(page.find("none (6x)"), std::string::npos);
    EXPECT_NE(page.find("the reference: ratio 1, 100 %"), std::string::npos);
}

TEST(ClassSpeedChart, TheSlowerIsFurtherRightAndTheWrongerLower)
{
    std::string const page = class_speed_page(a_class(), false);
    auto const circle_of = [&](const std::string& name) {
        std::size_t const title = page.find("<title>" + name);
        std::size_t const circle = page.rfind("<circle", title);
        double x = 0, y = 0;
        EXPECT_EQ(std::sscanf(page.c_str() + circle, "<circle cx=\"%lf\" cy=\"%lf\"", &x, &y), 2) << name;
        return std::pair{x, y};
    };
    auto const [alice_x, alice_y] = circle_of("alice_right_fast");
    auto const [bob_x, bob_y] = circle_of("bob_right_slow");
    auto const [carol_x, carol_y] = circle_of("carol_wrong_fast");
    auto const [dave_x, dave_y] = circle_of("dave_not_timed");
    EXPECT_GT(bob_x, alice_x + 100) << "4x is two doublings right of 1.1x";
    EXPECT_LT(carol_x, alice_x);
    EXPECT_GT(carol_y, alice_y + 100) << "25 % is far below 100 % (y grows downwards)";
    EXPECT_NEAR(alice_y, bob_y, 3);
    EXPECT_GT(dave_x, bob_x + 100) << "the untimed column is right of the plot";
    (void)dave_y;
}

TEST(ClassSpeedChart, ThePseudonymousPageNamesNobodyAndLinksNowhere)
{
    std::string const page = class_speed_page(a_class(), true);
    for (std::string const name : {"alice_", "bob_", "carol_", "dave_", "erin_"})
        EXPECT_EQ(page.find(name), std::string::npos) << name;
    EXPECT_EQ(page.find("students/"), std::string::npos);
    EXPECT_EQ(page.find("<a href"), std::string::npos);
    for (int k = 1; k <= 4; ++k)
        EXPECT_EQ(count_of(page, "<title>student " + std::to_string(k) + ":"), 1u) << k;
    EXPECT_NE(page.find("data-points=\"4\""), std::string::npos);
}

TEST(ClassSpeedChart, ASummaryOfAnotherShapeNamesTheKey)
{
    json broken = a_class();
    broken["students"][0]["exercises"]["bresenham"]["speed"]["speed"].erase("zero_marks_at");
    try {
        class_speed_page(broken, false);
        FAIL() << "read a speed test without its bounds";
    } catch (std::runtime_error const& e) {
        EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("zero_marks_at"), std::string::npos) << e.what();
    }
    EXPECT_NE(class_speed_page({{"students", json::array()}}, false).find("No speed test"), std::string::npos);

    json odd = a_class();  // red team 21: a speed of -9223372036854775808 %
    odd["students"][0]["exercises"]["bresenham"]["speed"]["speed"]["max_score"] = 1e-300;
    odd["students"][1]["exercises"]["bresenham"]["score"] = 1e300;
    std::string const page = class_speed_page(odd, false);
    EXPECT_EQ(page.find("-9223372036854775808"), std::string::npos);
    EXPECT_EQ(page.find("e+"), std::string::npos) << "no coordinate or hue of 1e18";
    EXPECT_NE(page.find("<title>bob_right_slow: accuracy 100 %"), std::string::npos);
}

}  // namespace
}  // namespace grader
