// The textures of the render tests, made by the harness (never downloaded): deterministic
// functions of (u, v), sampled into images. Periodic over [0, 1]^2, so that they tile.
#pragma once

#include "images/image.hpp"

#include <vector>

namespace grader {

Image checker_texture(int size, int squares);  // white and dark blue squares, squares x squares

// Bricks: 4 rows of 2 bricks (shifted by half a brick every other row) and mortar between them.
Image brick_color_texture(int size);
float brick_height(float u, float v);          // 1 on a brick (edges rounded), 0.15 in the mortar
std::vector<float> brick_height_texture(int size);  // size x size samples of brick_height
Image brick_normal_texture(int size);           // tangent-space normals of brick_height, encoded 0.5 + 0.5 n

}  // namespace grader
