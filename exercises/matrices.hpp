// Exercise 4 — transformation matrices (notes, sections 1.5 and 2.2).
// This header belongs to the harness: edit matrices.cpp only.
// GLM matrices are column-major, as in GLSL: m[column][row].
#pragma once

#include <glm/glm.hpp>

namespace ex {

// Homogeneous 4x4 matrices of the affine transformations.
glm::mat4 translation(glm::vec3 t);
glm::mat4 scaling(glm::vec3 s);
glm::mat4 rotation(glm::vec3 axis, float angle);  // axis need not be unit; angle in radians
glm::mat4 model_matrix(glm::vec3 t, glm::mat3 R, glm::vec3 s);  // T R S: scale, rotate, translate

// The notes' Proj matrix: z = -z_near maps to z_ndc = -1 and z = -z_far to +1. fov is the
// horizontal angle (radians) and aspect = width / height, so the diagonal starts
// 1 / tan(fov / 2), aspect / tan(fov / 2). (The notes write r = h / w: with square pixels the
// matrix as printed needs r = w / h, the ratio of the near window's half-width to its
// half-height.)
glm::mat4 perspective(float fov, float aspect, float z_near, float z_far);

// The camera's frame as the notes' Cam matrix: columns right, up, back, eye, with
// back = normalize(eye - target). When up is parallel to the view direction, any right-handed
// orthonormal frame with that back is accepted.
glm::mat4 camera_matrix(glm::vec3 eye, glm::vec3 target, glm::vec3 up);

// View = Cam^-1, computed through the transpose of the rotation (no general inverse).
glm::mat4 view_matrix(const glm::mat4& camera);

// The matrix that transforms normals: transpose(inverse) of the linear part of model.
glm::mat3 normal_matrix(const glm::mat4& model);

// m * (p, 1), then the division by w (homogenisation).
glm::vec3 to_ndc(const glm::mat4& m, glm::vec3 p);

}  // namespace ex
