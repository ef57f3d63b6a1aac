#include "judge/render_judge.hpp"
#include "judge/verdict.hpp"

#include "cases/find_test.hpp"
#include "exercises/tangent_space/tangent_space_cases.hpp"
#include "judge/show.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace grader {


namespace {

using namespace cases::tangent_space;
using Frame = std::optional<std::pair<glm::vec3, glm::vec3>>;

Frame frame_of(const json& j)
{
    if (j.is_null())
        return std::nullopt;
    if (!j.is_array() || j.size() != 2)
        throw DecodeError("expected null or [T, B]");
    return std::pair{decode_vec<3, float>(j[0]), decode_vec<3, float>(j[1])};
}

std::string show_frame(const Frame& f) { return f ? "T = " + show(f->first) + ", B = " + show(f->second) : "nullopt"; }

std::optional<std::string> check_triangle(int k, const TriangleCase& c, const json& s, const json& r, double tolerance)
{
    Frame const got = frame_of(s), expected = frame_of(r);
    bool const same = got.has_value() == expected.has_value() &&
                      (!got || (close(got->first, expected->first, tolerance) && close(got->second, expected->second, tolerance)));
    if (same)
        return std::nullopt;
    return fmt::format("case {} ({}): triangle_tangent(p0={}, p1={}, p2={}, uv0={}, uv1={}, uv2={})\n    expected {}\n    got      {}",
                       k, c.label, show(c.p0), show(c.p1), show(c.p2), show(c.uv0), show(c.uv1), show(c.uv2),
                       show_frame(expected), show_frame(got));
}

// Every tangent: finite, unit, orthogonal to its normal, w = +1 or -1; where the contract
// defines it, the reference's.
std::optional<std::string> check_tangents(int k, const TangentMesh& mesh, const json& s, const json& r, double tolerance)
{
    auto const vec4s = [](const json& j) { return decode_vector(j, [](const json& v) { return decode_vec<4, float>(v); }); };
    std::vector<glm::vec4> const got = vec4s(s), expected = vec4s(r);
    std::string const head = fmt::format("case {}: vertex_tangents on {} ({} vertices)\n", k, mesh.label, mesh.position.size());
    if (got.size() != mesh.position.size())
        return head + fmt::format("    {} tangents, expected {} (one per vertex)", got.size(), mesh.position.size());
    std::string problems;
    int count = 0;
    for (std::size_t v = 0; v < got.size(); ++v) {
        glm::vec3 const T(got[v]);
        glm::vec3 const N = mesh.normal[v];
        std::string problem;
        if (!std::isfinite(T.x) || !std::isfinite(T.y) || !std::isfinite(T.z) || !std::isfinite(got[v].w))
            problem = "is not finite";
        else if (std::abs(glm::length(T) - 1) > 1e-3)
            problem = fmt::format("has length {:.4g}, not 1", glm::length(T));
        else if (glm::length(N) > 0 && std::abs(glm::dot(T, N)) > 1e-3)
            problem = fmt::format("is not orthogonal to the normal {} (T.N = {:.3g})", show(N), glm::dot(T, N));
        else if (got[v].w != 1.0f && got[v].w != -1.0f)
            problem = fmt::format("has w = {}, not +1 or -1", show(got[v].w));
        else if (std::find(mesh.free_vertices.begin(), mesh.free_vertices.end(), int(v)) == mesh.free_vertices.end() &&
                 !close(got[v], expected[v], tolerance))
            problem = "differs from the expected " + show(expected[v]);
        if (!problem.empty() && ++count <= 3)
            problems += fmt::format("    vertex {} at {}: the tangent {} {}\n", v, show(mesh.position[v]), show(got[v]), problem);
    }
    if (count == 0)
        return std::nullopt;
    return head + fmt::format("    {} of {} tangents are wrong\n", count, got.size()) + problems;
}

std::optional<std::string> check_map(int k, const MapCase& c, const json& s, const json& r, double tolerance)
{
    glm::vec3 const got = decode_vec<3, float>(s), expected = decode_vec<3, float>(r);
    if (close(got, expected, tolerance))
        return std::nullopt;
    return fmt::format("case {} ({}): normal_from_map(TBN = (T={}, B={}, N={}), rgb={})\n    expected {}\n    got      {}", k,
                       c.label, show(c.T), show(c.B), show(c.N), show(c.rgb), show(expected), show(got));
}

}  // namespace

Verdict judge_tangent_space(const JudgeInput& input)
{
    for (RenderTest const& render : render_tests())
        if (render.name == input.test)
            return judge_render_image(render.mesh.label + " (" + render.name + "): " + render.shows, input);
    Test const& test = cases::find_test(tests(), input.test);
    double const tolerance = input.tolerance_or(test.function == Function::triangle_tangent ? 1e-4 : 1e-3);
    return judge_each_case(input, test.case_count(), [&](int k, const json& s, const json& r) {
        switch (test.function) {
        case Function::triangle_tangent: return check_triangle(k, test.triangles[k], s, r, tolerance);
        case Function::vertex_tangents: return check_tangents(k, test.meshes[k], s, r, tolerance);
        case Function::normal_from_map: return check_map(k, test.maps[k], s, r, tolerance);
        }
        return std::optional<std::string>();
    });
}

}  // namespace grader
