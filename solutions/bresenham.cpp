// Exercise 2 — Bresenham's line: the reference solution.
#include "bresenham.hpp"

#include <algorithm>
#include <cstdlib>

namespace ex {

namespace {

// The notes' loop for a line whose major axis is x and which goes towards +x, made integer by
// multiplying the error by 2 dx. sy is +1 or -1, the direction along the minor axis.
std::vector<glm::ivec2> walk_along_x(glm::ivec2 p0, int dx, int dy, int sy)
{
    std::vector<glm::ivec2> pixels;
    pixels.reserve(dx + 1);
    int error = 0;  // the notes' "erreur", times 2 dx
    int y = p0.y;
    for (int x = p0.x; x <= p0.x + dx; ++x) {
        pixels.push_back({x, y});
        error += 2 * dy;
        if (error > dx) {  // error > 1/2: the next pixel steps along y
            y += sy;
            error -= 2 * dx;
        }
    }
    return pixels;
}

}  // namespace

std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1)
{
    // Walk from the end with the smaller major coordinate, so that a line and its reverse cover
    // the same pixels (scanline relies on it), then restore the order p0 -> p1.
    bool const steep = std::abs(p1.y - p0.y) > std::abs(p1.x - p0.x);
    glm::ivec2 a = p0, b = p1;
    if (steep) {  // swap the roles of x and y
        a = {a.y, a.x};
        b = {b.y, b.x};
    }
    bool const reversed = a.x > b.x;
    if (reversed)
        std::swap(a, b);

    std::vector<glm::ivec2> pixels = walk_along_x(a, b.x - a.x, std::abs(b.y - a.y), b.y >= a.y ? 1 : -1);

    if (steep)
        for (glm::ivec2& pixel : pixels)
            pixel = {pixel.y, pixel.x};
    if (reversed)
        std::reverse(pixels.begin(), pixels.end());
    return pixels;
}

}  // namespace ex
