// normals.hpp's functions, answered by the reference in the prerequisite server.
#include "normals.hpp"

#include "probes/prerequisite_call.hpp"

namespace ex {

using namespace grader::prerequisites;

std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& position, const std::vector<glm::uvec3>& connectivity)
{
    Writer w;
    w.function("vertex_normals");
    w.array(position);
    w.array(connectivity);
    Reader answer = call(w);
    check_refusal(answer, answer.value<std::uint8_t>());
    return answer.array<glm::vec3>();
}

std::vector<std::vector<int>> one_ring(int vertex_count, const std::vector<glm::uvec3>& connectivity)
{
    Writer w;
    w.function("one_ring");
    w.value(vertex_count);
    w.array(connectivity);
    Reader answer = call(w);
    check_refusal(answer, answer.value<std::uint8_t>());
    std::vector<std::vector<int>> rings(answer.value<std::uint32_t>());
    for (auto& ring : rings)
        ring = answer.array<int>();
    return rings;
}

}  // namespace ex
