// The parallax exercise's tests, shared by the test program and the judge: GLSL unit tests over
// the two-bump height field (scenes/height_field.hpp), and renders of a brick plane.
#pragma once

#include "cases/case_codec.hpp"

#include <glm/glm.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace grader::cases::parallax {

enum class Function { parallax_uv, steep_parallax_uv };

struct Case {
    glm::vec2 uv;
    glm::vec3 V;  // unit, from the surface to the eye, tangent space
    float height_scale;
    int steps = 0;
    std::string label = {};  // the test's label when empty
};

struct UnitTest {
    std::string name;
    std::string label;
    Function function;
    std::vector<Case> cases;
    bool visible_crossing = false;  // judged against the exact intersection too
};

struct RenderTest {
    std::string name;
    std::string shows;
    Function function;
    float view_degrees;  // the eye's angle from the plane's normal
    int steps;
    float height_scale = 0.08f;
    int width = 64, height = 64;
    float azimuth_degrees = 0;  // the eye's turn about the normal, from -y (drawn from a seed)
};

inline constexpr int height_texture_width = 1024;  // the two bumps, sampled along u
inline constexpr int height_texture_height = 4;

// The fragments the charts measure: `count` uvs along the two bumps, seen at `degrees`.
std::vector<Case> measurement_cases(float degrees, int steps, int count = 100);
inline const std::vector<int> measured_steps = {1, 2, 4, 8, 16, 32, 64, 128};      // 0 is first order
inline const std::vector<float> measured_angles = {0, 20, 40, 55, 65, 72, 78, 82, 85, 87, 88.5f, 89.5f};

// The speed test (a timed test: the probe's serve_timed, the judge's judge_speed): each block one
// frame of the brick plane, speed_size x speed_size, steep parallax with speed_steps steps, the
// eye speed_eye_distance from the plane's centre at speed_view_degrees from its normal (the plane
// fills the frame), turned about the normal by a quarter turn drawn from the block's seed (the
// square plane covers the same pixels: every frame is as much work as another) and its
// height_scale drawn in [0.07, 0.09]. Record k of the answer is the frame's row k, as RGBA8.
inline constexpr int speed_size = 256;
inline constexpr int speed_steps = 32;
inline constexpr float speed_view_degrees = 60;
inline constexpr float speed_eye_distance = 1.2f;
struct SpeedFrame {
    float azimuth_degrees;
    float height_scale;
};
SpeedFrame speed_frame(std::uint64_t seed);
inline constexpr char speed_test[] = "speed";

const std::vector<UnitTest>& unit_tests();
const std::vector<RenderTest>& render_tests();
std::vector<std::string> test_names();  // the untimed ones: the unit tests, then the renders

// The unit tests' inputs as data, without the labels (for the tests of the harness: a GLSL exercise's
// program is the harness's own, and draws its cases from the seed).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Case, uv, V, height_scale, steps)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(UnitTest, name, function, cases)

}  // namespace grader::cases::parallax
