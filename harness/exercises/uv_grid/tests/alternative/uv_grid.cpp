// The grid built cell by cell with push_back and the normals from exercise 6: correct, and
// written differently from solutions/.
#include "uv_grid.hpp"

#include "normals.hpp"

namespace ex {

Mesh parametric_grid(const std::function<glm::vec3(float, float)>& S, int Nu, int Nv)
{
    Mesh mesh;
    if (Nu <= 1 || Nv <= 1)
        return mesh;
    for (int ku = 0; ku < Nu; ++ku)
        for (int kv = 0; kv < Nv; ++kv) {
            glm::vec2 const uv(float(ku) / float(Nu - 1), float(kv) / float(Nv - 1));
            mesh.position.push_back(S(uv.x, uv.y));
            mesh.uv.push_back(uv);
        }
    auto const index = [Nv](int ku, int kv) { return unsigned(kv + Nv * ku); };
    for (int ku = 0; ku + 1 < Nu; ++ku)
        for (int kv = 0; kv + 1 < Nv; ++kv) {
            mesh.connectivity.push_back({index(ku, kv), index(ku + 1, kv + 1), index(ku, kv + 1)});
            mesh.connectivity.push_back({index(ku, kv), index(ku + 1, kv), index(ku + 1, kv + 1)});
        }
    mesh.normal = vertex_normals(mesh.position, mesh.connectivity);
    return mesh;
}

}  // namespace ex
