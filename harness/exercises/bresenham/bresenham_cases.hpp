// The inputs of the bresenham tests, shared by the test program and the judge.
#pragma once

#include "cases/case_codec.hpp"

#include <glm/glm.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace grader::cases::bresenham {

struct Line {
    glm::ivec2 p0, p1;
    std::string note = {};  // under a seed (cases/seed.hpp): "drawn for you", or how it was moved
};

struct Test {
    std::string name;
    std::vector<Line> lines;
};

const std::vector<Test>& tests();

// The speed test's work for one block: `count` lines drawn from `seed` (the grader's, new for
// every block), in every octant, 20 to 2000 pixels long, all different, and of shapes (p1 - p0)
// drawn from two million: a memo of shapes, or a table computed ahead, does not pay.
std::vector<Line> speed_block(std::uint64_t seed, std::uint32_t count);

// The inputs as data: what a student's program is sent under a seed (cases/sent_cases.hpp), without
// the labels, which say how each case was moved.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Line, p0, p1)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Test, name, lines)

}  // namespace grader::cases::bresenham
