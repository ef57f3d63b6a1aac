// Tangents through Cramer's rule on the 2x2 system and a handedness from the determinant's
// sign: correct, and written differently from solutions/.
#include "tangent_space.hpp"

#include <algorithm>
#include <cmath>

namespace ex {

std::optional<std::pair<glm::vec3, glm::vec3>> triangle_tangent(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2,
                                                                glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2)
{
    glm::mat2 const duv(uv0 - uv1, uv2 - uv1);  // columns (du0, dv0), (du2, dv2)
    float const det = glm::determinant(duv);
    if (!(std::abs(det) > 1e-5f * glm::length(uv0 - uv1) * glm::length(uv2 - uv1)))
        return std::nullopt;
    glm::vec3 const e0 = p0 - p1, e2 = p2 - p1;
    if (glm::length(glm::cross(e0, e2)) <= 1e-6f * std::max({glm::dot(e0, e0), glm::dot(e2, e2), glm::dot(e2 - e0, e2 - e0)}))
        return std::nullopt;
    glm::mat2 const inverse = glm::inverse(duv);  // (T B) duv = (e0 e2)  =>  (T B) = (e0 e2) duv^-1
    glm::vec3 const T = e0 * inverse[0][0] + e2 * inverse[0][1];
    glm::vec3 const B = e0 * inverse[1][0] + e2 * inverse[1][1];
    return std::pair{glm::normalize(T), glm::normalize(B)};
}

std::vector<glm::vec4> vertex_tangents(const Mesh& mesh)
{
    std::vector<glm::vec3> t(mesh.position.size(), glm::vec3(0.0f)), b(mesh.position.size(), glm::vec3(0.0f));
    for (glm::uvec3 const& tri : mesh.connectivity)
        if (auto const frame = triangle_tangent(mesh.position[tri.x], mesh.position[tri.y], mesh.position[tri.z],
                                                mesh.uv[tri.x], mesh.uv[tri.y], mesh.uv[tri.z]))
            for (unsigned v : {tri.x, tri.y, tri.z}) {
                t[v] += frame->first;
                b[v] += frame->second;
            }
    std::vector<glm::vec4> result;
    for (std::size_t v = 0; v < mesh.position.size(); ++v) {
        glm::vec3 const n = mesh.normal[v];
        glm::vec3 const projected = t[v] - n * glm::dot(n, t[v]);
        if (glm::dot(projected, projected) < 1e-12f) {
            glm::vec3 const helper = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
            result.emplace_back(glm::normalize(glm::cross(n, glm::cross(helper, n))), 1.0f);
            continue;
        }
        glm::vec3 const T = glm::normalize(projected);
        result.emplace_back(T, glm::dot(glm::cross(n, T), b[v]) >= 0.0f ? 1.0f : -1.0f);
    }
    return result;
}

}  // namespace ex
