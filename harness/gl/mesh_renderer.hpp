// Draws a mesh that a student's code computed (positions, normals, uvs, tangents), lit by the
// harness's own shading (shaders/mesh.vert with mesh.frag or normal_mapped.frag).
#pragma once

#include "gl/gl_functions.hpp"
#include "images/image.hpp"
#include "scenes/mesh_view.hpp"

#include <string>

namespace grader {

// What is wrong with the mesh for drawing it (sizes, indices, NaN), or empty.
std::string mesh_problem(const RenderMesh& mesh);

// The context must have a vertex array bound. color_map and normal_map are textures, or 0.
// Throws std::invalid_argument with mesh_problem's message for a mesh that cannot be drawn.
Image render_mesh(GL& gl, GLuint program, const RenderMesh& mesh, const MeshView& view, GLuint color_map,
                  GLuint normal_map);

}  // namespace grader
