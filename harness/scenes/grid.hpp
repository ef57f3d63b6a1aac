// Grids of parametric surfaces in the notes' layout (vertex kv + Nv * ku at (u, v) =
// (ku / (Nu - 1), kv / (Nv - 1)), two triangles per cell in the notes' order), for the meshes the
// harness tests with. (Exercise 7 asks students to write the same; this is the harness's copy.)
#pragma once

#include <glm/glm.hpp>

#include <functional>
#include <vector>

namespace grader {

struct GridMesh {
    std::vector<glm::vec3> position;
    std::vector<glm::vec2> uv;  // (u, v)
    std::vector<glm::uvec3> connectivity;
};

GridMesh grid_mesh(const std::function<glm::vec3(float, float)>& S, int Nu, int Nv);

}  // namespace grader
