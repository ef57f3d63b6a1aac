// Exercise 6 — vertex normals and one-rings: the reference solution.
#include "normals.hpp"

#include <algorithm>

namespace ex {

std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& position,
                                      const std::vector<glm::uvec3>& connectivity)
{
    std::vector<glm::vec3> normal(position.size(), glm::vec3(0.0f));

    // accumulate the unit normal of each usable triangle on its vertices
    for (glm::uvec3 const& t : connectivity) {
        glm::vec3 const a = position[t[0]], b = position[t[1]], c = position[t[2]];
        glm::vec3 const n = glm::cross(b - a, c - a);
        float const longest = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
        if (glm::length(n) <= zero_area_epsilon * longest)
            continue;  // zero area: no normal
        glm::vec3 const unit = glm::normalize(n);
        for (int k = 0; k < 3; ++k)
            normal[t[k]] += unit;
    }

    // normalise; nothing to normalise gives (0, 0, 0)
    for (glm::vec3& n : normal) {
        float const length = glm::length(n);
        n = length > 1e-6f ? n / length : glm::vec3(0.0f);
    }
    return normal;
}

std::vector<std::vector<int>> one_ring(int vertex_count, const std::vector<glm::uvec3>& connectivity)
{
    std::vector<std::vector<int>> ring(std::size_t(std::max(vertex_count, 0)));
    for (int k_tri = 0; k_tri < int(connectivity.size()); ++k_tri)
        for (int k = 0; k < 3; ++k) {
            std::vector<int>& triangles = ring[connectivity[k_tri][k]];
            if (triangles.empty() || triangles.back() != k_tri)  // increasing, and once per triangle
                triangles.push_back(k_tri);
        }
    return ring;
}

}  // namespace ex
