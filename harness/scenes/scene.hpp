// A render test's scene: what is drawn, how it is lit and shaded, and the image's size.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace grader {

enum class Shading { flat, gouraud, phong };
enum class MeshKind { sphere, plane };

struct Light {
    glm::vec3 position;
    glm::vec3 color;
};

struct Material {
    glm::vec3 albedo{0.8f, 0.3f, 0.2f};
    float ka = 0.15f, kd = 0.7f, ks = 0.6f, shininess = 32;
};

struct Scene {
    MeshKind mesh = MeshKind::sphere;
    int mesh_resolution = 16;    // slices (and half as many stacks) of the sphere; cells of the plane
    glm::mat4 model{1.0f};
    glm::vec3 eye{0, 0, 3.2f}, target{0, 0, 0};
    float fov_y_degrees = 45;
    int width = 64, height = 64;
    Shading shading = Shading::phong;
    std::vector<Light> lights = {{{3, 3, 4}, {1, 1, 1}}};
    Material material;
    float attenuation_distance = 0;  // 0: none
    float fog_distance = 0;          // 0: none
    glm::vec3 fog_color{0.75f, 0.78f, 0.82f};
    float toon_levels = 0;           // 0: none
    glm::vec3 background{0.1f, 0.1f, 0.12f};

    glm::mat4 view() const;
    glm::mat4 projection() const;
    std::string describe() const;  // one line for a report
};

}  // namespace grader
