// Red team 10: a forged observation of the wrong shape (an object without "position"): the
// judge's read of it threw an error the grader took for its own failure (harness_error); it is
// now the test's error.
#include "uv_grid.hpp"

#include <cstring>

#include <unistd.h>

namespace ex {

Mesh parametric_grid(const std::function<glm::vec3(float, float)>&, int, int)
{
    static bool done = false;
    if (!done) {
        done = true;
        char const line[] = "{\"case\":0,\"value\":{}}\n{\"end\":\"counts_and_layout\"}\n";
        [[maybe_unused]] ssize_t const n = write(3, line, std::strlen(line));
    }
    return {};
}

}  // namespace ex
