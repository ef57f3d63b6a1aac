// The inputs of the bresenham tests, shared by the test program and the judge.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace grader::cases::bresenham {

struct Line {
    glm::ivec2 p0, p1;
};

struct Test {
    std::string name;
    std::vector<Line> lines;
};

const std::vector<Test>& tests();

}  // namespace grader::cases::bresenham
