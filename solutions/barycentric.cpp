// Exercise 1 — barycentric coordinates: the reference solution.
#include "barycentric.hpp"

#include <algorithm>
#include <cmath>

namespace ex {

namespace {

float longest_edge_squared(glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    return std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
}

bool is_degenerate(glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    glm::vec3 const n = glm::cross(b - a, c - a);
    return glm::length(n) <= degenerate_epsilon * longest_edge_squared(a, b, c);
}

}  // namespace

std::optional<glm::vec3> barycentric(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    if (is_degenerate(a, b, c))
        return std::nullopt;

    // twice the signed areas, measured along the normal n: dot(n, cross) / |n|
    glm::vec3 const n = glm::cross(b - a, c - a);
    float const A_123 = glm::dot(n, n);
    float const A_p23 = glm::dot(n, glm::cross(b - p, c - p));
    float const A_p31 = glm::dot(n, glm::cross(c - p, a - p));
    float const A_p12 = glm::dot(n, glm::cross(a - p, b - p));

    return glm::vec3(A_p23 / A_123, A_p31 / A_123, A_p12 / A_123);
}

bool inside_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    if (is_degenerate(a, b, c))
        return false;

    // necessary condition: p lies in the plane of the triangle
    glm::vec3 const n = glm::normalize(glm::cross(b - a, c - a));
    float const longest_edge = std::sqrt(longest_edge_squared(a, b, c));
    if (std::abs(glm::dot(p - a, n)) > inside_epsilon * longest_edge)
        return false;

    // sufficient condition: the three coordinates lie in [0, 1]
    glm::vec3 const bary = *barycentric(p, a, b, c);
    for (int k = 0; k < 3; ++k)
        if (bary[k] < -inside_epsilon || bary[k] > 1.0f + inside_epsilon)
            return false;
    return true;
}

glm::vec3 interpolate(glm::vec3 bary, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2)
{
    return bary.x * v0 + bary.y * v1 + bary.z * v2;
}

std::optional<float> ray_triangle(glm::vec3 origin, glm::vec3 dir, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    if (is_degenerate(a, b, c))
        return std::nullopt;

    // the ray meets the plane dot(x - a, n) = 0 at origin + t dir
    glm::vec3 const n = glm::normalize(glm::cross(b - a, c - a));
    float const along_normal = glm::dot(dir, n);
    if (std::abs(along_normal) <= inside_epsilon * glm::length(dir))
        return std::nullopt;  // parallel to the plane
    float const t = glm::dot(a - origin, n) / along_normal;
    if (t < 0.0f)
        return std::nullopt;  // behind the origin

    // the hit point lies in the plane: test its barycentric coordinates
    glm::vec3 const bary = *barycentric(origin + t * dir, a, b, c);
    for (int k = 0; k < 3; ++k)
        if (bary[k] < -inside_epsilon || bary[k] > 1.0f + inside_epsilon)
            return std::nullopt;
    return t;
}

}  // namespace ex
