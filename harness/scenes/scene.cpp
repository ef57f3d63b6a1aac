#include "scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <fmt/format.h>

namespace grader {

glm::mat4 Scene::view() const { return glm::lookAt(eye, target, glm::vec3(0, 1, 0)); }

glm::mat4 Scene::projection() const
{
    return glm::perspective(glm::radians(fov_y_degrees), float(width) / float(height), 0.1f, 100.0f);
}

std::string Scene::describe() const
{
    char const* modes[] = {"flat", "Gouraud", "Phong"};
    std::string text = fmt::format("{} {}x{}, {} shading, {} light{}", mesh == MeshKind::sphere ? "a sphere" : "a plane",
                                   width, height, modes[int(shading)], lights.size(), lights.size() == 1 ? "" : "s");
    if (attenuation_distance > 0)
        text += fmt::format(", attenuation d_att = {:g}", attenuation_distance);
    if (fog_distance > 0)
        text += fmt::format(", fog d_fog = {:g}", fog_distance);
    if (toon_levels > 0)
        text += fmt::format(", toon with {:g} levels", toon_levels);
    return text;
}

}  // namespace grader
