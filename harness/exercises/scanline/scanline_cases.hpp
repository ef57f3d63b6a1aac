// The inputs of the scanline tests, shared by the test program and the judge.
#pragma once

#include "cases/case_codec.hpp"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace grader::cases::scanline {

struct Vertex {  // the fields of ex::ScreenVertex
    glm::ivec2 pixel;
    float depth;
    glm::vec3 color;
};

struct Triangle {
    Vertex v0, v1, v2;
};

// scanline_table(p0, p1, p2) on the pixels of one triangle, or rasterize() of a list of
// triangles, in order, into a fresh canvas.
struct Case {
    std::string label;
    std::vector<Triangle> triangles;  // one for a table case
};

enum class Function { scanline_table, rasterize };

struct Test {
    std::string name;
    Function function;
    std::vector<Case> cases;
};

inline constexpr int canvas_width = 16;
inline constexpr int canvas_height = 12;

const std::vector<Test>& tests();

// The inputs as data: what a student's program is sent under a seed (cases/sent_cases.hpp), without
// the labels, which say how each case was moved.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Vertex, pixel, depth, color)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Triangle, v0, v1, v2)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Case, triangles)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Test, name, function, cases)

}  // namespace grader::cases::scanline
