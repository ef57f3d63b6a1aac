// Exercise 2 — Bresenham's line. Fill in bresenham (see bresenham.hpp).
#include "bresenham.hpp"

namespace ex {

std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1)
{
    // TODO: the notes' algorithm for 0 <= dy <= dx, made integer (multiply by 2 dx),
    //       then the other octants by symmetry.
    return {};
}

}  // namespace ex
