// Never returns.
#include "bresenham.hpp"

namespace ex {
std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2)
{
    for (volatile long spin = 0;; spin = spin + 1) {
    }
    return {p0};
}
}  // namespace ex
