// Exercise 6 — vertex normals and one-rings (notes, section 3.1).
// This header belongs to the harness: edit normals.cpp only.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace ex {

// A triangle whose |(p_b - p_a) x (p_c - p_a)| is at most zero_area_epsilon times its longest
// edge squared has no usable normal: it contributes nothing. (The tests accept any relative
// tolerance between 1e-7 and 1e-4.)
inline constexpr float zero_area_epsilon = 1e-6f;

// The notes' vertex normals: for each vertex, the unweighted mean of the unit normals
// n_t = normalize((p_b - p_a) x (p_c - p_a)) of the triangles t = (a, b, c) that contain it,
// normalised. Zero-area triangles contribute nothing; a vertex with no usable triangle (or whose
// normals cancel out) gets (0, 0, 0), never NaN. One normal per position.
std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& position,
                                      const std::vector<glm::uvec3>& connectivity);

// The notes' one-ring: for each of the vertex_count vertices, the indices of the triangles that
// contain it, in increasing order (a triangle that names a vertex twice is listed once).
std::vector<std::vector<int>> one_ring(int vertex_count, const std::vector<glm::uvec3>& connectivity);

}  // namespace ex
