// barycentric.hpp's functions as the prerequisite server answers them, with the reference.
#include "barycentric.hpp"

#include "probes/prerequisite_server.hpp"

namespace grader::prerequisites {

namespace {

glm::vec3 vec3(Reader& in)
{
    return in.value<glm::vec3>();
}

void answer_barycentric(Reader& in, Writer& out)
{
    check_may_call("barycentric");
    glm::vec3 const p = vec3(in), a = vec3(in), b = vec3(in), c = vec3(in);
    check_triangle(a, b, c, "barycentric");
    std::optional<glm::vec3> const bary = ex::barycentric(p, a, b, c);
    out.value(std::uint8_t(bary.has_value()));
    out.value(bary.value_or(glm::vec3(0)));
}

void answer_inside_triangle(Reader& in, Writer& out)
{
    check_may_call("inside_triangle");
    glm::vec3 const p = vec3(in), a = vec3(in), b = vec3(in), c = vec3(in);
    check_triangle(a, b, c, "inside_triangle");
    out.value(std::uint8_t(ex::inside_triangle(p, a, b, c)));
}

void answer_interpolate(Reader& in, Writer& out)
{
    check_may_call("interpolate");  // a weighted sum: nothing a student cannot write in a line
    glm::vec3 const bary = vec3(in), v0 = vec3(in), v1 = vec3(in), v2 = vec3(in);
    out.value(answered);
    out.value(ex::interpolate(bary, v0, v1, v2));
}

void answer_ray_triangle(Reader& in, Writer& out)
{
    check_may_call("ray_triangle");
    glm::vec3 const origin = vec3(in), dir = vec3(in), a = vec3(in), b = vec3(in), c = vec3(in);
    std::optional<float> const t = ex::ray_triangle(origin, dir, a, b, c);
    out.value(std::uint8_t(t.has_value()));
    out.value(t.value_or(0.0f));
}

}  // namespace

std::vector<ServedFunction> barycentric_served_functions()
{
    return {{"barycentric", answer_barycentric},
            {"inside_triangle", answer_inside_triangle},
            {"interpolate", answer_interpolate},
            {"ray_triangle", answer_ray_triangle}};
}

}  // namespace grader::prerequisites
