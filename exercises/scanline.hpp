// Exercise 3 — scanline rasterization with a depth buffer (notes, sections 2.3 and 2.5).
// This header belongs to the harness: edit scanline.cpp only.
#pragma once

#include "canvas.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace ex {

// One row of the scanline table: the pixels x_min..x_max (both included) of row y.
struct Span {
    int y;
    int x_min;
    int x_max;
};

// The notes' scanline table of the triangle (p0, p1, p2): the edges (p0, p1), (p1, p2), (p2, p0)
// discretised with bresenham(), then for each row the smallest and largest x of the edge pixels.
// One span per row from the lowest to the highest y, in increasing y.
std::vector<Span> scanline_table(glm::ivec2 p0, glm::ivec2 p1, glm::ivec2 p2);

// A vertex already projected on the screen: its pixel, its depth (z_ndc) and its colour.
struct ScreenVertex {
    glm::ivec2 pixel;
    float depth;
    glm::vec3 color;
};

// Fills every span of the triangle's scanline table. For each pixel (x, y) of a span, colour and
// depth are interpolated with the barycentric coordinates of the point (x, y, 0) in the triangle
// of the vertices' pixels (not clamped), and the fragment is kept only where its depth is smaller
// than canvas.depth (the notes' Z-buffer). Pixels outside the canvas are ignored. A degenerate
// triangle (a point, a segment: barycentric() gives nullopt) draws nothing.
void rasterize(Canvas& canvas, const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2);

}  // namespace ex
