// Exercise 6 — vertex normals and one-rings. Fill in the two functions (see normals.hpp).
#include "normals.hpp"

namespace ex {

std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& position,
                                      const std::vector<glm::uvec3>& connectivity)
{
    // TODO: accumulate each triangle's unit normal on its three vertices, then normalise.
    return {};
}

std::vector<std::vector<int>> one_ring(int vertex_count, const std::vector<glm::uvec3>& connectivity)
{
    // TODO: for each triangle k_tri, add k_tri to the list of each of its vertices.
    return {};
}

}  // namespace ex
