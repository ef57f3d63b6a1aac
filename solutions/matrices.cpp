// Exercise 4 — transformation matrices: the reference solution.
#include "matrices.hpp"

#include <cmath>

namespace ex {

glm::mat4 translation(glm::vec3 t)
{
    glm::mat4 m(1.0f);
    m[3] = glm::vec4(t, 1.0f);  // the last column
    return m;
}

glm::mat4 scaling(glm::vec3 s)
{
    glm::mat4 m(1.0f);
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    return m;
}

glm::mat4 rotation(glm::vec3 axis, float angle)
{
    // Rodrigues: R = cos I + sin [u]x + (1 - cos) u u^T
    glm::vec3 const u = glm::normalize(axis);
    float const c = std::cos(angle), s = std::sin(angle);
    glm::mat3 const cross_u(0.0f, u.z, -u.y,   // column 0
                            -u.z, 0.0f, u.x,   // column 1
                            u.y, -u.x, 0.0f);  // column 2
    glm::mat3 const outer_u(u.x * u, u.y * u, u.z * u);
    return glm::mat4(c * glm::mat3(1.0f) + s * cross_u + (1.0f - c) * outer_u);
}

glm::mat4 model_matrix(glm::vec3 t, glm::mat3 R, glm::vec3 s)
{
    return translation(t) * glm::mat4(R) * scaling(s);
}

glm::mat4 perspective(float fov, float aspect, float z_near, float z_far)
{
    float const f = 1.0f / std::tan(fov / 2.0f);
    glm::mat4 m(0.0f);
    m[0][0] = f;
    m[1][1] = aspect * f;
    m[2][2] = -(z_far + z_near) / (z_far - z_near);
    m[3][2] = -2.0f * z_near * z_far / (z_far - z_near);
    m[2][3] = -1.0f;
    return m;
}

glm::mat4 camera_matrix(glm::vec3 eye, glm::vec3 target, glm::vec3 up)
{
    glm::vec3 const back = glm::normalize(eye - target);
    glm::vec3 right = glm::cross(up, back);
    if (glm::length(right) <= 1e-6f * glm::length(up)) {
        // up is parallel to the view direction: take the world axis least aligned with back
        glm::vec3 const a = glm::abs(back);
        glm::vec3 const axis = a.x <= a.y && a.x <= a.z ? glm::vec3(1, 0, 0)
                             : a.y <= a.z             ? glm::vec3(0, 1, 0)
                                                      : glm::vec3(0, 0, 1);
        right = glm::cross(axis, back);
    }
    right = glm::normalize(right);
    glm::vec3 const true_up = glm::cross(back, right);
    return glm::mat4(glm::vec4(right, 0.0f), glm::vec4(true_up, 0.0f), glm::vec4(back, 0.0f),
                     glm::vec4(eye, 1.0f));
}

glm::mat4 view_matrix(const glm::mat4& camera)
{
    glm::mat3 const O_transpose = glm::transpose(glm::mat3(camera));
    glm::vec3 const eye = glm::vec3(camera[3]);
    glm::mat4 view(O_transpose);
    view[3] = glm::vec4(-O_transpose * eye, 1.0f);
    return view;
}

glm::mat3 normal_matrix(const glm::mat4& model)
{
    return glm::transpose(glm::inverse(glm::mat3(model)));
}

glm::vec3 to_ndc(const glm::mat4& m, glm::vec3 p)
{
    glm::vec4 const q = m * glm::vec4(p, 1.0f);
    return glm::vec3(q) / q.w;
}

}  // namespace ex
