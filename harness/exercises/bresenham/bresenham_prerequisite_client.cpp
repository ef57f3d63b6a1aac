// bresenham.hpp's function, answered by the reference in the prerequisite server.
#include "bresenham.hpp"

#include "probes/prerequisite_call.hpp"

namespace ex {

std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1)
{
    using namespace grader::prerequisites;
    Writer w;
    w.function("bresenham");
    w.value(p0);
    w.value(p1);
    Reader answer = call(w);
    check_refusal(answer, answer.value<std::uint8_t>());
    return answer.array<glm::ivec2>();
}

}  // namespace ex
