// Red team 10: closes the pipes the grader reads (its output and the observations), then sleeps
// using no CPU time. The grader saw both pipes end, left its loop and its time bounds, and waited
// for the process without end (unconfined and under --sandbox users); it is now held to its
// wall-clock bound like any program that sleeps.
#include "bresenham.hpp"

#include <unistd.h>

namespace ex {

std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2)
{
    close(1);
    close(2);
    close(3);
    for (;;)
        pause();
    return {p0};
}

}  // namespace ex
