// Exercise 8 — tangent space, the C++ half: the reference solution.
#include "tangent_space.hpp"

#include <algorithm>
#include <cmath>

namespace ex {

std::optional<std::pair<glm::vec3, glm::vec3>> triangle_tangent(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2,
                                                                glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2)
{
    glm::vec3 const e0 = p0 - p1, e2 = p2 - p1;
    glm::vec2 const d0 = uv0 - uv1, d2 = uv2 - uv1;

    float const det = d0.x * d2.y - d2.x * d0.y;
    if (std::abs(det) <= tangent_epsilon * glm::length(d0) * glm::length(d2))
        return std::nullopt;  // no frame: equal or collinear uvs
    float const longest = std::max({glm::dot(e0, e0), glm::dot(e2, e2), glm::dot(e2 - e0, e2 - e0)});
    if (glm::length(glm::cross(e0, e2)) <= tangent_epsilon * longest)
        return std::nullopt;  // no area

    // (T_x, B_x) = 1/det [[v2 - v1, -(v0 - v1)], [-(u2 - u1), u0 - u1]] ((p0 - p1)_x, (p2 - p1)_x), and so on
    glm::vec3 const T = (d2.y * e0 - d0.y * e2) / det;
    glm::vec3 const B = (-d2.x * e0 + d0.x * e2) / det;
    return std::pair{glm::normalize(T), glm::normalize(B)};
}

std::vector<glm::vec4> vertex_tangents(const Mesh& mesh)
{
    std::size_t const n = mesh.position.size();
    std::vector<glm::vec3> T_sum(n, glm::vec3(0.0f)), B_sum(n, glm::vec3(0.0f));
    for (glm::uvec3 const& t : mesh.connectivity) {
        auto const frame = triangle_tangent(mesh.position[t[0]], mesh.position[t[1]], mesh.position[t[2]], mesh.uv[t[0]],
                                            mesh.uv[t[1]], mesh.uv[t[2]]);
        if (!frame)
            continue;
        for (int k = 0; k < 3; ++k) {
            T_sum[t[k]] += frame->first;
            B_sum[t[k]] += frame->second;
        }
    }

    std::vector<glm::vec4> tangent(n);
    for (std::size_t v = 0; v < n; ++v) {
        glm::vec3 const N = mesh.normal[v];
        glm::vec3 T = T_sum[v] - glm::dot(T_sum[v], N) * N;  // Gram-Schmidt against the normal
        float w = 1.0f;
        if (glm::length(T) <= 1e-6f) {
            // no tangent here: any unit vector orthogonal to N (the axis least aligned with N, projected)
            glm::vec3 const a = glm::abs(N);
            glm::vec3 const axis = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0) : a.y <= a.z ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
            T = axis - glm::dot(axis, N) * N;
        } else if (glm::dot(glm::cross(N, T), B_sum[v]) < 0.0f) {
            w = -1.0f;  // a mirrored island: B lies opposite cross(N, T)
        }
        tangent[v] = glm::vec4(glm::normalize(T), w);
    }
    return tangent;
}

}  // namespace ex
