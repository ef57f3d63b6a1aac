// The meshes the render tests draw, as triangle lists with each triangle's centre and normal
// on its three vertices (for flat shading).
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace grader {

struct SceneVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec3 face_center;
    glm::vec3 face_normal;
};

// The unit sphere, slices around the axis y and stacks from pole to pole; analytic normals.
std::vector<SceneVertex> sphere_mesh(int slices, int stacks);
// The square [-1, 1]^2 of the plane y = 0, n x n cells, normal +y.
std::vector<SceneVertex> plane_mesh(int n);

}  // namespace grader
