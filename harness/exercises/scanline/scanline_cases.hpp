// The inputs of the scanline tests, shared by the test program and the judge.
#pragma once

#include "cases/case_codec.hpp"

#include <glm/glm.hpp>
#include <cstdint>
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

// The speed test's work for one block (a timed test: the probe's serve_timed, the judge's
// judge_speed): `count` triangles drawn from `seed` (the grader's, new for every block) and
// rasterized, in the order drawn, into a fresh canvas of speed_width x 2 * count pixels (512x512
// for 256): small, medium and large triangles, slivers a few pixels wide, a few degenerate ones
// (a point, three pixels in a line), so many of each in every block and their sizes spread evenly
// over their ranges (one block as much work as another); centres over the canvas and a margin around it (some
// triangles partly or entirely off the canvas), vertices in either winding, no edge of a drawn
// triangle with a tie for bresenham() (so any correct bresenham gives the same table). Each triangle's depths
// lie in a layer of its own (the layers drawn in another order than the triangles), so that the
// depth test decides every overlap by far more than any rounding. Record k of the answer is rows
// 2k and 2k + 1 of the canvas, as floats: for each pixel, left to right, r, g, b and depth.
inline constexpr int speed_width = 512;
inline constexpr int speed_rows_per_record = 2;
std::vector<Triangle> speed_triangles(std::uint64_t seed, std::uint32_t count);

// The inputs as data: what a student's program is sent under a seed (cases/sent_cases.hpp), without
// the labels, which say how each case was moved.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Vertex, pixel, depth, color)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Triangle, v0, v1, v2)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Case, triangles)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Test, name, function, cases)

}  // namespace grader::cases::scanline
