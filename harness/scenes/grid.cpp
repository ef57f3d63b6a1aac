#include "grid.hpp"

namespace grader {

GridMesh grid_mesh(const std::function<glm::vec3(float, float)>& S, int Nu, int Nv)
{
    GridMesh mesh;
    for (int kv = 0; kv < Nv; ++kv)
        for (int ku = 0; ku < Nu; ++ku) {
            glm::vec2 const uv(float(ku) / float(Nu - 1), float(kv) / float(Nv - 1));
            mesh.position.push_back(S(uv.x, uv.y));
            mesh.uv.push_back(uv);
        }
    auto const at = [Nu](int ku, int kv) { return unsigned(ku + Nu * kv); };
    for (int kv = 0; kv < Nv - 1; ++kv)
        for (int ku = 0; ku < Nu - 1; ++ku) {  // the cell's diagonal from (u + 1, v) to (u, v + 1)
            mesh.connectivity.push_back({at(ku, kv), at(ku + 1, kv), at(ku, kv + 1)});
            mesh.connectivity.push_back({at(ku + 1, kv), at(ku + 1, kv + 1), at(ku, kv + 1)});
        }
    return mesh;
}

}  // namespace grader
