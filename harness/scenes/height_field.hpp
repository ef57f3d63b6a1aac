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
std::vector<float> height_texture(const HeightField& h, int width, int height);  // texel centres

// The exact visible uv (V unit, V.z > 0), found by a fine march from t = 1 down and a bisection.
glm::vec2 exact_visible_uv(const HeightField& h, glm::vec2 uv, glm::vec3 V, float height_scale);

}  // namespace grader
