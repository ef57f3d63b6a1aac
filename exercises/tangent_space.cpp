// Exercise 8 — tangent space, the C++ half. Fill in the two functions (see tangent_space.hpp);
// the GLSL half is shaders/normal_map.glsl.
#include "tangent_space.hpp"

namespace ex {

std::optional<std::pair<glm::vec3, glm::vec3>> triangle_tangent(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2,
                                                                glm::vec2 uv0, glm::vec2 uv1, glm::vec2 uv2)
{
    // TODO: the notes' 2x2 inverse, one component at a time; check the determinant first.
    return std::nullopt;
}

std::vector<glm::vec4> vertex_tangents(const Mesh& mesh)
{
    // TODO: accumulate T and B per vertex, then Gram-Schmidt against the normal, then w.
    return {};
}

}  // namespace ex
