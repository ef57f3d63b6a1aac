// A mesh computed by a student's C++ and how the harness draws it (gl/mesh_renderer.hpp).
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace grader {

struct RenderMesh {
    std::vector<glm::vec3> position, normal;
    std::vector<glm::vec2> uv;        // may be empty
    std::vector<glm::vec4> tangent;   // may be empty; w is the handedness
    std::vector<glm::uvec3> connectivity;
};

enum class MeshShading { lit = 0, textured = 1, normal_mapped = 2 };

struct MeshView {
    glm::mat4 model{1.0f};
    glm::vec3 eye{0, 0, 3}, target{0, 0, 0}, up{0, 1, 0};
    glm::vec3 light{3, 4, 5};
    glm::vec3 color{0.8f, 0.55f, 0.3f};
    MeshShading shading = MeshShading::lit;
    int width = 64, height = 64;
};

}  // namespace grader
