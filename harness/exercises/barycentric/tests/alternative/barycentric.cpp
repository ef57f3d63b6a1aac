// Barycentric coordinates by Cramer's rule on the 2x2 system p - a = beta (b - a) + gamma (c - a),
// and ray/triangle by Möller–Trumbore: correct, and written differently from solutions/.
#include "barycentric.hpp"

#include <algorithm>
#include <cmath>

namespace ex {

namespace {

float longest_edge(glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    return std::sqrt(std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)}));
}

bool degenerate(glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    float const L = longest_edge(a, b, c);
    return glm::length(glm::cross(b - a, c - a)) <= 1e-6f * L * L;
}

bool in_unit_range(glm::vec3 bary)
{
    float const eps = 2e-5f;
    return bary.x >= -eps && bary.y >= -eps && bary.z >= -eps && bary.x <= 1 + eps && bary.y <= 1 + eps &&
           bary.z <= 1 + eps;
}

}  // namespace

std::optional<glm::vec3> barycentric(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    if (degenerate(a, b, c))
        return std::nullopt;
    glm::vec3 const e1 = b - a, e2 = c - a, d = p - a;
    float const d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
    float const d1 = glm::dot(d, e1), d2 = glm::dot(d, e2);
    float const det = d11 * d22 - d12 * d12;
    float const beta = (d22 * d1 - d12 * d2) / det;
    float const gamma = (d11 * d2 - d12 * d1) / det;
    return glm::vec3(1.0f - beta - gamma, beta, gamma);
}

bool inside_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    if (degenerate(a, b, c))
        return false;
    glm::vec3 const n = glm::normalize(glm::cross(b - a, c - a));
    if (std::abs(glm::dot(p - a, n)) > 2e-5f * longest_edge(a, b, c))
        return false;
    return in_unit_range(*barycentric(p, a, b, c));
}

glm::vec3 interpolate(glm::vec3 bary, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2)
{
    return glm::mat3(v0, v1, v2) * bary;
}

std::optional<float> ray_triangle(glm::vec3 origin, glm::vec3 dir, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    if (degenerate(a, b, c))
        return std::nullopt;
    glm::vec3 const e1 = b - a, e2 = c - a;
    glm::vec3 const h = glm::cross(dir, e2);
    float const det = glm::dot(e1, h);
    if (std::abs(det) <= 1e-5f * glm::length(dir) * glm::length(glm::cross(e1, e2)))
        return std::nullopt;
    glm::vec3 const s = origin - a;
    float const u = glm::dot(s, h) / det;
    glm::vec3 const q = glm::cross(s, e1);
    float const v = glm::dot(dir, q) / det;
    float const t = glm::dot(e2, q) / det;
    if (t < 0 || !in_unit_range({1 - u - v, u, v}))
        return std::nullopt;
    return t;
}

}  // namespace ex
