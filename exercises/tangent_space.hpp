// Exercise 8 — tangent space (notes, section 3.2). The C++ half; the GLSL half is
// exercises/shaders/normal_map.glsl. This header belongs to the harness: edit
// tangent_space.cpp only.
#pragma once

#include "mesh.hpp"

#include <glm/glm.hpp>
#include <optional>
#include <utility>
#include <vector>

namespace ex {

// The tests accept any relative tolerance between 1e-7 and 1e-4.
inline constexpr float tangent_epsilon = 1e-6f;

// The notes' system for the triangle (p0, p1, p2) with texture coordinates (uv0, uv1, uv2):
//   p0 - p1 = (u0 - u1) T + (v0 - v1) B,    p2 - p1 = (u2 - u1) T + (v2 - v1) B,
// solved with the 2x2 inverse of the notes; T and B normalised. nullopt when the determinant
// (u0 - u1)(v2 - v1) - (u2 - u1)(v0 - v1) is at most tangent_epsilon |uv0 - uv1| |uv2 - uv1|
// (all three uvs equal, or distinct but collinear: no edge is zero, yet there is no frame), or
// when the triangle has no area (|(p0 - p1) x (p2 - p1)| at most tangent_epsilon times its
// longest edge squared).
std::optional<std::pair<glm::vec3, glm::vec3>> triangle_tangent(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2,
                                                                glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2);

// One tangent per vertex (mesh.normal holds the vertex normals): the sum of the unit T of the
// triangles around the vertex that have one, made orthogonal to the vertex normal N
// (T - (T.N) N) and normalised. w, the handedness, is +1 when the sum of their B lies on the
// side of cross(N, T), -1 when it lies opposite (a mirrored UV island). Where no triangle has a
// tangent, or the sum is along N: any unit vector orthogonal to N, with w = +1.
std::vector<glm::vec4> vertex_tangents(const Mesh& mesh);

}  // namespace ex
