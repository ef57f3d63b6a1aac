// Vertex normals through the one-ring (each vertex sums the unit normals of its triangles), with
// std::sort and an absolute-free relative test: correct, and written differently from solutions/.
#include "normals.hpp"

#include <algorithm>
#include <cmath>

namespace ex {

std::vector<std::vector<int>> one_ring(int vertex_count, const std::vector<glm::uvec3>& connectivity)
{
    std::vector<std::vector<int>> ring(std::size_t(std::max(0, vertex_count)));
    for (std::size_t t = 0; t < connectivity.size(); ++t)
        for (int k = 0; k < 3; ++k)
            ring[connectivity[t][k]].push_back(int(t));
    for (std::vector<int>& triangles : ring) {
        std::sort(triangles.begin(), triangles.end());
        triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
    }
    return ring;
}

std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& position,
                                      const std::vector<glm::uvec3>& connectivity)
{
    std::vector<glm::vec3> face_normal(connectivity.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t < connectivity.size(); ++t) {
        glm::vec3 const& a = position[connectivity[t].x];
        glm::vec3 const& b = position[connectivity[t].y];
        glm::vec3 const& c = position[connectivity[t].z];
        glm::vec3 const n = glm::cross(b - a, c - a);
        float const edge = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
        if (glm::length(n) > 1e-5f * edge * edge)
            face_normal[t] = glm::normalize(n);
    }
    std::vector<glm::vec3> normal(position.size(), glm::vec3(0.0f));
    std::vector<std::vector<int>> const ring = one_ring(int(position.size()), connectivity);
    for (std::size_t v = 0; v < position.size(); ++v) {
        glm::vec3 sum(0.0f);
        for (int t : ring[v])  // a triangle repeated in the connectivity counts as often as it appears
            for (int k = 0; k < 3; ++k)
                if (connectivity[std::size_t(t)][k] == v) {
                    sum += face_normal[std::size_t(t)];
                    break;
                }
        if (glm::dot(sum, sum) > 1e-12f)
            normal[v] = sum / std::sqrt(glm::dot(sum, sum));
    }
    return normal;
}

}  // namespace ex
