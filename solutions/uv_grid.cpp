// Exercise 7 — parametric surfaces as UV grids: the reference solution.
#include "uv_grid.hpp"

#include "normals.hpp"

namespace ex {

Mesh parametric_grid(const std::function<glm::vec3(float, float)>& S, int Nu, int Nv)
{
    Mesh mesh;
    if (Nu < 2 || Nv < 2)
        return mesh;

    // the positions and texture coordinates, vertex kv + Nv * ku
    mesh.position.resize(std::size_t(Nu) * Nv);
    mesh.uv.resize(std::size_t(Nu) * Nv);
    for (int ku = 0; ku < Nu; ku++) {
        for (int kv = 0; kv < Nv; kv++) {
            float const u = ku / (Nu - 1.0f);
            float const v = kv / (Nv - 1.0f);
            mesh.position[kv + Nv * ku] = S(u, v);
            mesh.uv[kv + Nv * ku] = {u, v};
        }
    }

    // two triangles per cell of the grid
    for (int ku = 0; ku < Nu - 1; ku++) {
        for (int kv = 0; kv < Nv - 1; kv++) {
            unsigned int const idx = kv + Nv * ku;
            glm::uvec3 const triangle_1 = {idx, idx + 1 + Nv, idx + 1};
            glm::uvec3 const triangle_2 = {idx, idx + Nv, idx + 1 + Nv};
            mesh.connectivity.push_back(triangle_1);
            mesh.connectivity.push_back(triangle_2);
        }
    }

    mesh.normal = vertex_normals(mesh.position, mesh.connectivity);
    return mesh;
}

}  // namespace ex
