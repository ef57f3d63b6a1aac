// barycentric.hpp's functions, answered by the reference in the prerequisite server.
#include "barycentric.hpp"

#include "probes/prerequisite_call.hpp"

namespace ex {

namespace {

using namespace grader::prerequisites;

Reader call_with(const char* function, std::initializer_list<glm::vec3> arguments)
{
    Writer w;
    w.function(function);
    for (glm::vec3 const& a : arguments)
        w.value(a);
    Reader answer = call(w);
    return answer;
}

}  // namespace

std::optional<glm::vec3> barycentric(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    Reader answer = call_with("barycentric", {p, a, b, c});
    auto const has = answer.value<std::uint8_t>();
    check_refusal(answer, has);
    auto const value = answer.value<glm::vec3>();
    return has ? std::optional<glm::vec3>(value) : std::nullopt;
}

bool inside_triangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    Reader answer = call_with("inside_triangle", {p, a, b, c});
    auto const inside = answer.value<std::uint8_t>();
    check_refusal(answer, inside);
    return inside != 0;
}

glm::vec3 interpolate(glm::vec3 bary, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2)
{
    Reader answer = call_with("interpolate", {bary, v0, v1, v2});
    check_refusal(answer, answer.value<std::uint8_t>());
    return answer.value<glm::vec3>();
}

std::optional<float> ray_triangle(glm::vec3 origin, glm::vec3 dir, glm::vec3 a, glm::vec3 b, glm::vec3 c)
{
    Reader answer = call_with("ray_triangle", {origin, dir, a, b, c});
    auto const has = answer.value<std::uint8_t>();
    check_refusal(answer, has);
    auto const value = answer.value<float>();
    return has ? std::optional<float>(value) : std::nullopt;
}

}  // namespace ex
