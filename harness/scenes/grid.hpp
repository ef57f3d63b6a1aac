// Grids of parametric surfaces for the meshes the harness tests with: vertex ku + Nu * kv at
// (u, v) = (ku / (Nu - 1), kv / (Nv - 1)), two triangles per cell split along the diagonal from
// (u + 1, v) to (u, v + 1), both facing along S_u x S_v. Not the notes' layout (vertex kv + Nv *
// ku, the other diagonal), which exercise 7 asks students to write: this file, public in the kit,
// is no solution of it.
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
