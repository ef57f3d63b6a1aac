// A set of pixels drawn as text against the expected set, the way Scotty3D's tests show rasters:
//   #  expected and obtained       ?  MISSING: expected, not obtained
//   !  EXTRA: obtained, not expected   ~  WRONG DATA: obtained where expected, wrong value
//   .  neither
// Row y = 0 is at the top, as in the canvas; the axes are labelled.
#pragma once

#include <glm/glm.hpp>

#include <set>
#include <string>

namespace grader {

struct PixelLess {
    bool operator()(glm::ivec2 a, glm::ivec2 b) const { return a.y != b.y ? a.y < b.y : a.x < b.x; }
};
using PixelSet = std::set<glm::ivec2, PixelLess>;

// Empty when the pixels span more than max_size in either direction (too large to read).
std::string raster_picture(const PixelSet& expected, const PixelSet& obtained, const PixelSet& wrong_data = {},
                           int max_size = 48);

}  // namespace grader
