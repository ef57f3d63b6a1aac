// GLM's own functions where they exist (translate, scale, rotate, perspective with the vertical
// fov derived from the horizontal one): correct, and written differently from solutions/.
#include "matrices.hpp"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace ex {

glm::mat4 translation(glm::vec3 t) { return glm::translate(glm::mat4(1.0f), t); }
glm::mat4 scaling(glm::vec3 s) { return glm::scale(glm::mat4(1.0f), s); }
glm::mat4 rotation(glm::vec3 axis, float angle) { return glm::rotate(glm::mat4(1.0f), angle, axis); }

glm::mat4 model_matrix(glm::vec3 t, glm::mat3 R, glm::vec3 s)
{
    return glm::scale(glm::translate(glm::mat4(1.0f), t) * glm::mat4(R), s);
}

glm::mat4 perspective(float fov, float aspect, float z_near, float z_far)
{
    float const fov_y = 2.0f * std::atan(std::tan(fov / 2.0f) / aspect);
    return glm::perspective(fov_y, aspect, z_near, z_far);
}

glm::mat4 camera_matrix(glm::vec3 eye, glm::vec3 target, glm::vec3 up)
{
    glm::vec3 const back = glm::normalize(eye - target);
    glm::vec3 side = glm::cross(up, back);
    if (glm::dot(side, side) < 1e-10f * glm::dot(up, up)) {
        glm::vec3 const helper = std::abs(back.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
        side = glm::cross(helper, back);
    }
    glm::vec3 const right = glm::normalize(side);
    glm::mat4 camera(1.0f);
    camera[0] = glm::vec4(right, 0);
    camera[1] = glm::vec4(glm::cross(back, right), 0);
    camera[2] = glm::vec4(back, 0);
    camera[3] = glm::vec4(eye, 1);
    return camera;
}

glm::mat4 view_matrix(const glm::mat4& camera)
{
    glm::mat4 view(glm::transpose(glm::mat3(camera)));
    for (int row = 0; row < 3; ++row)
        view[3][row] = -glm::dot(glm::vec3(camera[row]), glm::vec3(camera[3]));
    return view;
}

glm::mat3 normal_matrix(const glm::mat4& model) { return glm::inverseTranspose(glm::mat3(model)); }

glm::vec3 to_ndc(const glm::mat4& m, glm::vec3 p)
{
    glm::vec4 const q = m * glm::vec4(p, 1.0f);
    return glm::vec3(q.x / q.w, q.y / q.w, q.z / q.w);
}

}  // namespace ex
