// Exercise 7 — parametric surfaces as UV grids. Fill in parametric_grid (see uv_grid.hpp).
// You may call vertex_normals(): when the grader grades this file, the reference version of
// exercise 6 answers your calls.
#include "uv_grid.hpp"

#include "normals.hpp"

namespace ex {

Mesh parametric_grid(const std::function<glm::vec3(float, float)>& S, int Nu, int Nv)
{
    // TODO: positions and uv, then the connectivity, then the normals.
    return {};
}

}  // namespace ex
