// The inputs of the bresenham tests, shared by the test program and the judge.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace grader::cases::bresenham {

struct Line {
    glm::ivec2 p0, p1;
    bool drawn = false;  // drawn from the student's seed (cases/seed.hpp)
};

struct Test {
    std::string name;
    std::vector<Line> lines;
};

const std::vector<Test>& tests();

// The speed test's work: lines in every octant, 20 to 300 pixels long; the first few are judged
// for correctness too (speed counts only for right answers).
std::vector<Line> speed_lines();
inline constexpr int speed_checked_lines = 8;
inline constexpr int speed_rounds = 21;  // blocks of the student's and of the reference's, interleaved

}  // namespace grader::cases::bresenham
