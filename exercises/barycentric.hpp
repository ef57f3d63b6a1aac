// Exercise 1 — barycentric coordinates (notes, section 1.4).
// This header belongs to the harness: edit barycentric.cpp only.
#pragma once

#include <glm/glm.hpp>
#include <optional>

namespace ex {

// Tolerances the tests are built around. Any value between 1e-7 and 1e-4 passes the tests.
// A triangle is degenerate when |(b - a) x (c - a)| <= degenerate_epsilon * (longest edge)^2:
// the test is relative, so a tiny triangle is not degenerate because it is small.
inline constexpr float degenerate_epsilon = 1e-6f;
// inside_triangle: the distance to the plane may be up to inside_epsilon * (longest edge),
// and each coordinate may leave [0, 1] by inside_epsilon (points on edges are inside).
inline constexpr float inside_epsilon = 1e-5f;

// Signed barycentric coordinates (alpha, beta, gamma) of p, a point in the plane of (a, b, c):
// p = alpha a + beta b + gamma c and alpha + beta + gamma = 1. The notes' areas A_p23, A_p31,
// A_p12 are measured along the triangle's normal n = (b - a) x (c - a), so a coordinate is
// negative when p is outside the opposite edge. nullopt when the triangle is degenerate.
std::optional<glm::vec3> barycentric(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c);

// The notes' intersection test: p is in the plane of the triangle, then 0 <= alpha, beta,
// gamma <= 1 (with the tolerances above). Points on edges and vertices are inside.
// false for a degenerate triangle.
bool inside_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c);

// alpha v0 + beta v1 + gamma v2, with bary = (alpha, beta, gamma).
glm::vec3 interpolate(glm::vec3 bary, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2);

// The parameter t >= 0 such that origin + t dir lies on the triangle (the distance when dir is
// unit). nullopt for a miss, a ray parallel to the plane, a hit behind the origin (t < 0) or
// a degenerate triangle. Points on the edges count as hits (inside_epsilon).
std::optional<float> ray_triangle(glm::vec3 origin, glm::vec3 dir, glm::vec3 a, glm::vec3 b, glm::vec3 c);

}  // namespace ex
