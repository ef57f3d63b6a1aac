// The inputs of the uv_grid tests, shared by the test program and the judge.
#pragma once

#include <glm/glm.hpp>

#include <functional>
#include <string>
#include <vector>

namespace grader::cases::uv_grid {

struct Surface {
    std::string name;
    std::function<glm::vec3(float, float)> S;
    std::function<glm::vec3(glm::vec3)> outward;  // the outward direction at a point; empty for none
};

struct Grid {
    Surface surface;
    int Nu, Nv;
};

struct Test {
    std::string name;
    std::vector<Grid> grids;
    bool check_orientation = false;  // the normals must point outwards
};

const std::vector<Test>& tests();

}  // namespace grader::cases::uv_grid
