// Exercise 7 — parametric surfaces as UV grids (notes, section 3.1).
// This header belongs to the harness: edit uv_grid.cpp only.
#pragma once

#include "mesh.hpp"

#include <functional>

namespace ex {

// The notes' grid of the surface S over [0, 1]^2, Nu x Nv samples: vertex kv + Nv * ku at
// (u, v) = (ku / (Nu - 1), kv / (Nv - 1)) with position S(u, v) and uv (u, v); for each cell
// (ku, kv) with idx = kv + Nv * ku, the two triangles {idx, idx + 1 + Nv, idx + 1} and
// {idx, idx + Nv, idx + 1 + Nv}, in that order; normals from vertex_normals() (exercise 6).
// Nu or Nv below 2 gives an empty mesh.
Mesh parametric_grid(const std::function<glm::vec3(float, float)>& S, int Nu, int Nv);

}  // namespace ex
