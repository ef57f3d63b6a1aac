// The inputs of the matrices tests, shared by the test program and the judge.
#pragma once

#include "cases/case_codec.hpp"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace grader::cases::matrices {

enum class Function {
    translation, scaling, rotation, model_matrix, perspective, camera_matrix, view_matrix, normal_matrix, to_ndc
};

// The arguments of one call; each function reads its own fields.
struct Case {
    std::string label;
    glm::vec3 t{0.0f}, s{1.0f};                       // translation, scaling, model_matrix
    glm::vec3 axis{0, 0, 1};                          // rotation
    float angle = 0;
    glm::mat3 R{1.0f};                                // model_matrix
    float fov = 1, aspect = 1, z_near = 1, z_far = 2;  // perspective
    glm::vec3 eye{0.0f}, target{0, 0, -1}, up{0, 1, 0};  // camera_matrix
    glm::mat4 m{1.0f};                                // view_matrix, normal_matrix, to_ndc
    glm::vec3 p{0.0f};                                // to_ndc
};

struct Test {
    std::string name;
    Function function;
    std::vector<Case> cases;
};

const std::vector<Test>& tests();

// The inputs as data: what a student's program is sent under a seed (cases/sent_cases.hpp), without
// the labels, which say how each case was moved.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Case, t, s, axis, angle, R, fov, aspect, z_near, z_far, eye, target, up, m, p)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Test, name, function, cases)

}  // namespace grader::cases::matrices
