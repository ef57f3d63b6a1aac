// Exercise 1 — barycentric coordinates. Fill in the four functions (see barycentric.hpp).
#include "barycentric.hpp"

namespace ex {

std::optional<glm::vec3> barycentric(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    // TODO: n = (b - a) x (c - a); nullopt when the triangle is degenerate;
    //       alpha = A_p23 / A_123, beta = A_p31 / A_123, gamma = A_p12 / A_123 (signed areas).
    return std::nullopt;
}

bool inside_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    // TODO: p in the plane of (a, b, c), then each coordinate in [0, 1].
    return false;
}

glm::vec3 interpolate(glm::vec3 bary, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2)
{
    // TODO: alpha v0 + beta v1 + gamma v2.
    return glm::vec3(0.0f);
}

std::optional<float> ray_triangle(glm::vec3 origin, glm::vec3 dir, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    // TODO: intersect the ray with the plane of the triangle, then test the hit point.
    return std::nullopt;
}

}  // namespace ex
