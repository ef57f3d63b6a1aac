// The inputs of the barycentric tests, shared by the test program and the judge.
#pragma once

#include "cases/case_codec.hpp"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace grader::cases::barycentric {

enum class Function { barycentric, inside_triangle, interpolate, ray_triangle };

// One call. barycentric and inside_triangle: p and the triangle (a, b, c). ray_triangle: the
// ray (origin, dir) and the triangle. interpolate: bary and the values (v0, v1, v2) in a, b, c.
struct Case {
    std::string label;
    glm::vec3 p, a, b, c;
    glm::vec3 dir{0.0f};
};

struct Test {
    std::string name;
    Function function;
    std::vector<Case> cases;
};

const std::vector<Test>& tests();

// The inputs as data: what a student's program is sent under a seed (cases/sent_cases.hpp), without
// the labels, which say how each case was moved.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Case, p, a, b, c, dir)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Test, name, function, cases)

}  // namespace grader::cases::barycentric
