// Exercise 2 — Bresenham's line (notes, section 2.3).
// This header belongs to the harness: edit bresenham.cpp only.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace ex {

// The pixels of the segment [p0, p1], with integer arithmetic only: all eight octants, both end
// points included, ordered from p0 to p1, exactly one pixel per step along the major axis (the
// axis of the larger of |dx|, |dy|). p0 == p1 gives the single pixel p0.
// Graded by properties: each pixel lies within 1/2 of the ideal line along the minor axis, so
// any correct way of breaking ties earns full marks.
std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1);

}  // namespace ex
