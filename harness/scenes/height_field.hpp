// The parallax exercise's ground truth: a height field h(u, v) in [0, 1] and the exact visible
// point of an eye ray over it, with the contract's convention (CONTRACT.md, 9): the point at
// height t is at uv + t * height_scale * V.xy / V.z, and the visible one is the highest t with
// t <= h(that point).
#pragma once

#include <glm/glm.hpp>

#include <functional>
#include <vector>

namespace grader {

using HeightField = std::function<float(glm::vec2)>;

// Two bumps along u (constant along v), periodic: the contract's case where the relief hides
// itself from a grazing eye.
float two_bumps(glm::vec2 uv);
// The steepest slope of two_bumps, |grad h| at most: 0.9 pi / (2 * 0.1), its narrower bump's, rounded up.
inline constexpr double two_bumps_steepest_slope = 14.2;
std::vector<float> height_texture(const HeightField& h, int width, int height);  // texel centres

// The exact visible uv (V unit, V.z > 0), found by a fine march from t = 1 down (20,000 steps) and
// a bisection between the last two steps. With a bound on h's slope (0: none), the march skips the
// steps that the bound shows to be in the air with room to spare: the same steps are found, and
// the same point, bit for bit, at a hundredth of the cost.
glm::vec2 exact_visible_uv(const HeightField& h, glm::vec2 uv, glm::vec3 V, float height_scale,
                           double steepest_slope = 0);

}  // namespace grader
