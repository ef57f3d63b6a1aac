// The notes' loop with its error term, generalised to the eight octants by swapping and
// mirroring, breaking ties the other way (>= where solutions/ has >): correct, different pixels.
#include "bresenham.hpp"

#include <cstdlib>

namespace ex {

std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1)
{
    int const dx = std::abs(p1.x - p0.x), dy = std::abs(p1.y - p0.y);
    int const sx = p1.x >= p0.x ? 1 : -1, sy = p1.y >= p0.y ? 1 : -1;
    bool const steep = dy > dx;
    int const major = steep ? dy : dx, minor = steep ? dx : dy;

    std::vector<glm::ivec2> pixels;
    glm::ivec2 p = p0;
    int error = 0;  // the notes' erreur, times 2 * major
    for (int k = 0; k <= major; ++k) {
        pixels.push_back(p);
        error += 2 * minor;
        bool const step_minor = error >= major;  // erreur >= 0.5, as printed in the notes
        if (step_minor)
            error -= 2 * major;
        if (steep) {
            p.y += sy;
            if (step_minor)
                p.x += sx;
        } else {
            p.x += sx;
            if (step_minor)
                p.y += sy;
        }
    }
    return pixels;
}

}  // namespace ex
