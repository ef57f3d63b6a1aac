// A point turned about an axis through a centre: how a seed moves a render's eye, lights and
// model by a drawn amount (cases/seed.hpp, tests_for_seed).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace grader {

inline glm::vec3 turned(glm::vec3 p, glm::vec3 centre, glm::vec3 axis, float degrees)
{
    glm::mat4 const turn = glm::rotate(glm::mat4(1.0f), glm::radians(degrees), glm::normalize(axis));
    return centre + glm::vec3(turn * glm::vec4(p - centre, 0.0f));
}

}  // namespace grader
