// bresenham.hpp's function as the prerequisite server answers it, with the reference (the calls
// are the student's: a line too long to hold is refused).
#include "bresenham.hpp"

#include "probes/prerequisite_server.hpp"

#include <algorithm>
#include <cstdlib>

namespace grader::prerequisites {

namespace {

void answer_bresenham(Reader& in, Writer& out)
{
    check_may_call("bresenham");
    auto const p0 = in.value<glm::ivec2>(), p1 = in.value<glm::ivec2>();
    check_pixel(p0, "bresenham");
    check_pixel(p1, "bresenham");
    glm::i64vec2 const d = glm::i64vec2(p1) - glm::i64vec2(p0);
    if (std::max(std::abs(d.x), std::abs(d.y)) >= std::int64_t(most_elements))
        throw std::runtime_error("a line of more than 2^24 pixels");
    out.value(answered);
    out.array(ex::bresenham(p0, p1));
}

}  // namespace

std::vector<ServedFunction> bresenham_served_functions()
{
    return {{"bresenham", answer_bresenham}};
}

}  // namespace grader::prerequisites
