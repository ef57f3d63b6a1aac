// Exercise 3 — scanline rasterization. Fill in the two functions (see scanline.hpp).
// You may call bresenham() and barycentric(): when the grader grades this file, the reference
// versions of exercises 1 and 2 answer your calls, so a bug there costs points only once.
#include "scanline.hpp"

#include "barycentric.hpp"
#include "bresenham.hpp"

namespace ex {

std::vector<Span> scanline_table(glm::ivec2 p0, glm::ivec2 p1, glm::ivec2 p2)
{
    // TODO: 1. discretise the three edges with bresenham();
    //       2. for each row y, keep the smallest and largest x of the edge pixels.
    return {};
}

void rasterize(Canvas& canvas, const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2)
{
    // TODO: 3. fill each span: interpolate colour and depth, keep the fragment if it is closer
    //          than the depth buffer.
}

}  // namespace ex
