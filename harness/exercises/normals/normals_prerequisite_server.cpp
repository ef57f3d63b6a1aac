// normals.hpp's functions as the prerequisite server answers them, with the reference (the calls
// are the student's: an index out of range, which the reference does not check, is refused).
#include "normals.hpp"

#include "probes/prerequisite_server.hpp"

#include <algorithm>

namespace grader::prerequisites {

namespace {

void answer_vertex_normals(Reader& in, Writer& out)
{
    check_may_call("vertex_normals");
    auto const position = in.array<glm::vec3>();
    check_positions(position, "vertex_normals");
    auto const connectivity = in.array<glm::uvec3>();
    for (glm::uvec3 const& t : connectivity)
        if (std::max({t.x, t.y, t.z}) >= position.size())
            throw std::runtime_error("a triangle's index is out of range");
    out.value(answered);
    out.array(ex::vertex_normals(position, connectivity));
}

void answer_one_ring(Reader& in, Writer& out)
{
    check_may_call("one_ring");
    auto const count = in.value<int>();
    auto const connectivity = in.array<glm::uvec3>();
    if (count < 0 || std::uint32_t(count) > most_elements)
        throw std::runtime_error("one_ring of " + std::to_string(count) + " vertices");
    for (glm::uvec3 const& t : connectivity)
        if (std::max({t.x, t.y, t.z}) >= std::uint32_t(count))
            throw std::runtime_error("a triangle's index is out of range");
    auto const rings = ex::one_ring(count, connectivity);
    out.value(answered);
    out.value(std::uint32_t(rings.size()));
    for (auto const& ring : rings)
        out.array(ring);
}

}  // namespace

std::vector<ServedFunction> normals_served_functions()
{
    return {{"vertex_normals", answer_vertex_normals}, {"one_ring", answer_one_ring}};
}

}  // namespace grader::prerequisites
