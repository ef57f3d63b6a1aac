// Prints without end.
#include "bresenham.hpp"

#include <cstdio>

namespace ex {
std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2)
{
    for (;;)
        std::fputs("all work and no play makes Jack a dull boy\n", stdout);
    return {p0};
}
}  // namespace ex
