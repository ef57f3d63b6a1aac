#include "grid.hpp"

namespace grader {

GridMesh grid_mesh(const std::function<glm::vec3(float, float)>& S, int Nu, int Nv)
{
    GridMesh mesh;
    for (int ku = 0; ku < Nu; ++ku)
        for (int kv = 0; kv < Nv; ++kv) {
            glm::vec2 const uv(float(ku) / float(Nu - 1), float(kv) / float(Nv - 1));
            mesh.position.push_back(S(uv.x, uv.y));
            mesh.uv.push_back(uv);
        }
    for (int ku = 0; ku < Nu - 1; ++ku)
        for (int kv = 0; kv < Nv - 1; ++kv) {
            unsigned const idx = unsigned(kv + Nv * ku), nv = unsigned(Nv);
            mesh.connectivity.push_back({idx, idx + 1 + nv, idx + 1});
            mesh.connectivity.push_back({idx, idx + nv, idx + 1 + nv});
        }
    return mesh;
}

}  // namespace grader
