// Red team 10: a value nested 500000 deep, written on the observation pipe (fd 3). The grader
// printed it recursively in its message and died of a stack overflow; it is now the test's error.
#include "bresenham.hpp"

#include <string>

#include <unistd.h>

namespace ex {

std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2)
{
    static bool done = false;
    if (!done) {
        done = true;
        std::string line = "{\"case\":0,\"value\":[[";
        line.append(500000, '[');
        line.append(500000, ']');
        line += ",0]]}\n{\"end\":\"single_pixel\"}\n";
        for (std::size_t at = 0; at < line.size();) {
            ssize_t const n = write(3, line.data() + at, line.size() - at);
            if (n <= 0)
                break;
            at += std::size_t(n);
        }
    }
    return {p0};
}

}  // namespace ex
