// The inputs of the scanline tests, shared by the test program and the judge.
#pragma once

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

}  // namespace grader::cases::scanline
