#include "parallax_cases.hpp"

#include "cases/find_test.hpp"
#include "cases/seed.hpp"
#include "cases/variation.hpp"

#include <algorithm>
#include <cmath>

namespace grader::cases::parallax {

namespace {

using glm::vec2;
using glm::vec3;

// The unit vector at `degrees` from the normal, towards the azimuth `azimuth_degrees`.
vec3 view(float degrees, float azimuth_degrees = 0)
{
    float const a = glm::radians(degrees), b = glm::radians(azimuth_degrees);
    return {std::sin(a) * std::cos(b), std::sin(a) * std::sin(b), std::cos(a)};
}

// Drawn for each student (cases/seed.hpp): any uv of the height map, views up to 70 degrees from
// the normal (the clamp of V.z does not act) towards any azimuth, height_scale 0.02 to 0.1.
std::vector<Case> drawn_offsets()
{
    Draw draw("parallax.parallax_offset");
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    std::vector<Case> cases;
    for (int k = 0; k < 3; ++k) {
        vec2 const uv{in(0, 1), in(0, 1)};
        float const degrees = in(0, 70), azimuth = in(0, 360), height_scale = in(0.02, 0.1);
        cases.push_back({uv, view(degrees, azimuth), height_scale, 0, "drawn for you"});
    }
    return cases;
}

std::vector<UnitTest> make_unit_tests()
{
    std::vector<Case> crossing;  // the contract's case: two bumps at 72 degrees, 128 steps
    for (int k = 0; k < 200; ++k)
        crossing.push_back({{float(k) / 200.0f, 0.5f}, view(72), 0.1f, 128});
    return {
        {"parallax_offset", "first-order offsets", Function::parallax_uv,
         {{{0.3f, 0.5f}, view(30), 0.1f}, {{0.62f, 0.2f}, view(60, 90), 0.05f}, {{0.1f, 0.8f}, view(45, 200), 0.1f},
          {{0.25f, 0.5f}, view(0), 0.1f}}},
        {"parallax_height_scale_zero", "height_scale 0 leaves uv unchanged", Function::parallax_uv,
         {{{0.3f, 0.5f}, view(60), 0.0f}, {{0.62f, 0.4f}, view(80, 45), 0.0f}, {{0.3f, 0.5f}, view(60), 0.1f}}},
        {"parallax_grazing", "grazing views: the clamp of V.z keeps the offset finite", Function::parallax_uv,
         {{{0.3f, 0.5f}, view(85), 0.1f}, {{0.3f, 0.5f}, view(89.9f), 0.1f}, {{0.62f, 0.5f}, view(90), 0.1f}}},
        // and some of few steps, where the interpolation between the last two samples moves the
        // answer by far more than the tolerance wherever the crossing falls (with 64 steps a
        // crossing near a sample moves it by less: under one seed, a march without it passed)
        {"steep_march", "the march from the top, 8 to 64 steps", Function::steep_parallax_uv,
         {{{0.2f, 0.5f}, view(45), 0.1f, 16}, {{0.5f, 0.5f}, view(45), 0.1f, 64}, {{0.55f, 0.3f}, view(60, 180), 0.1f, 32},
          {{0.9f, 0.7f}, view(30, 10), 0.08f, 64}, {{0.35f, 0.6f}, view(50, 90), 0.1f, 8},
          {{0.7f, 0.4f}, view(40, 270), 0.1f, 12}, {{0.15f, 0.25f}, view(55, 45), 0.1f, 10}}},
        {"steep_one_step", "one step: the line from t = 1 to t = 0", Function::steep_parallax_uv,
         {{{0.2f, 0.5f}, view(45), 0.1f, 1}, {{0.5f, 0.5f}, view(60, 180), 0.1f, 1}}},
        {"steep_grazing", "grazing views stay finite and bounded", Function::steep_parallax_uv,
         {{{0.2f, 0.5f}, view(89.9f), 0.1f, 32}, {{0.6f, 0.5f}, view(90), 0.1f, 32}}},
        {"uvs_outside", "uv outside [0, 1]: the height map repeats", Function::steep_parallax_uv,
         {{{1.3f, -0.4f}, view(45), 0.1f, 32}, {{-2.1f, 5.5f}, view(50, 180), 0.1f, 32}}},
        {"steep_visible_crossing", "two bumps seen at 72 degrees, 128 steps, 200 fragments: the visible crossing",
         Function::steep_parallax_uv, crossing, true},
    };
}

std::vector<RenderTest> make_render_tests()
{
    return {
        {"render_parallax", "first-order parallax at 45 degrees", Function::parallax_uv, 45, 0},
        {"render_steep", "steep parallax at 45 degrees, 32 steps", Function::steep_parallax_uv, 45, 32},
        {"render_steep_oblique", "steep parallax at 70 degrees, 32 steps: the bricks hide the mortar", Function::steep_parallax_uv, 70, 32},
        {"render_grazing", "first-order parallax at 84 degrees: the clamp keeps it bounded", Function::parallax_uv, 84, 0},
    };
}

// Drawn for each student (cases/seed.hpp): the view up to 4 degrees nearer or further from the
// normal, but not beyond 86 (there the clamp flattens the parallax so much that a render without
// any comes within 3 % of the reference: red team 9), turned about it by up to 20.
void move_view(RenderTest& test, Draw& draw)
{
    test.view_degrees += float(draw.uniform(-4, std::min(4.0f, 86 - test.view_degrees)));
    test.azimuth_degrees = either_way(draw, 5, 20);
}

std::string moved_by(glm::ivec2 shift)
{
    return "uv moved by (" + std::to_string(shift.x) + ", " + std::to_string(shift.y) + ")";
}

// Under a seed: every fragment's uv moved by whole periods of the height map, which repeats (up to
// 3 in u and in v, not both 0), and by a drawn fraction (up to 0.05 each way; the crossing's row of
// fragments by up to one fragment along it): other heights under it. Its view turned about the
// normal by up to 30 degrees, and up to 3 degrees nearer or further from it below 80 (a grazing
// view stays as grazing); height_scale times 0.85 to 1.15 (0 stays 0); from 16 steps, up to 3
// more or fewer. So the answer is not a public one moved (red team 8 shifted those back).
void move_case(UnitTest& test, Draw& draw)
{
    glm::ivec2 const shift = drawn_shift(draw, 3);
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    vec2 const row_shift{in(0, 1.0 / 200), 0};
    for (Case& c : test.cases) {
        c.uv += vec2(shift) + (test.visible_crossing ? row_shift : vec2{in(-0.05, 0.05), in(-0.05, 0.05)});
        float degrees = glm::degrees(std::acos(std::clamp(c.V.z, -1.0f, 1.0f)));
        float const azimuth = glm::degrees(std::atan2(c.V.y, c.V.x)) + in(-30, 30);
        if (degrees < 80)
            degrees = std::max(0.0f, degrees + in(-3, 3));
        c.V = view(degrees, azimuth);
        c.height_scale *= in(0.85, 1.15);
        if (c.steps >= 16 && !test.visible_crossing)
            c.steps += draw.integer(-3, 3);
        c.label = moved(c.label.empty() ? test.label : c.label, moved_by(shift) + " and a fraction, its view and scale changed");
    }
}

}  // namespace

std::vector<Case> measurement_cases(float degrees, int steps, int count)
{
    std::vector<Case> cases;
    for (int k = 0; k < count; ++k)
        cases.push_back({{(float(k) + 0.5f) / float(count), 0.5f}, view(degrees), 0.1f, steps});
    return cases;
}

SpeedFrame speed_frame(std::uint64_t seed)
{
    SplitMix64 random(seed);
    float const quarter_turns = float(random.next() % 4);
    float const unit = float(random.next() >> 40) * (1.0f / float(1 << 24));  // in [0, 1)
    return {90 * quarter_turns, 0.07f + 0.02f * unit};
}

const std::vector<UnitTest>& unit_tests()
{
    return tests_for_seed<UnitTest>(
        "parallax", make_unit_tests, move_case, "parallax_offset", &UnitTest::cases, drawn_offsets);
}

const std::vector<RenderTest>& render_tests()
{
    return tests_for_seed<RenderTest>("parallax", make_render_tests, move_view);
}

std::vector<std::string> test_names() { return cases::test_names(unit_tests(), render_tests()); }

}  // namespace grader::cases::parallax
