// Exercise 4 — transformation matrices. Fill in the functions (see matrices.hpp).
// Careful: GLM is column-major, m[c][r] is column c, row r; glm::mat4(...) with 16 numbers
// takes them column by column.
#include "matrices.hpp"

namespace ex {

glm::mat4 translation(glm::vec3 t)
{
    // TODO
    return glm::mat4(0.0f);
}

glm::mat4 scaling(glm::vec3 s)
{
    // TODO
    return glm::mat4(0.0f);
}

glm::mat4 rotation(glm::vec3 axis, float angle)
{
    // TODO: normalise the axis first (Rodrigues' formula).
    return glm::mat4(0.0f);
}

glm::mat4 model_matrix(glm::vec3 t, glm::mat3 R, glm::vec3 s)
{
    // TODO: T R S
    return glm::mat4(0.0f);
}

glm::mat4 perspective(float fov, float aspect, float z_near, float z_far)
{
    // TODO: the notes' Proj matrix (section 2.2)
    return glm::mat4(0.0f);
}

glm::mat4 camera_matrix(glm::vec3 eye, glm::vec3 target, glm::vec3 up)
{
    // TODO: right, up, back as the first three columns (back = normalize(eye - target)), eye as the last.
    return glm::mat4(0.0f);
}

glm::mat4 view_matrix(const glm::mat4& camera)
{
    // TODO: (O^T, -O^T eye)
    return glm::mat4(0.0f);
}

glm::mat3 normal_matrix(const glm::mat4& model)
{
    // TODO
    return glm::mat3(0.0f);
}

glm::vec3 to_ndc(const glm::mat4& m, glm::vec3 p)
{
    // TODO
    return glm::vec3(0.0f);
}

}  // namespace ex
