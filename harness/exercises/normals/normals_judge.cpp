#include "judge/render_judge.hpp"
#include "judge/verdict.hpp"

#include "cases/find_test.hpp"
#include "exercises/normals/normals_cases.hpp"
#include "judge/show.hpp"

#include <fmt/format.h>

namespace grader {

namespace {

using namespace cases::normals;

std::string mesh_text(const TestMesh& mesh)
{
    return fmt::format("{} ({} vertices, {} triangles)", mesh.label, mesh.position.size(), mesh.connectivity.size());
}

std::optional<std::string> check_normals(int k, const TestMesh& mesh, const json& s, const json& r, double tolerance)
{
    auto const vec3s = [](const json& j) { return decode_vector(j, [](const json& v) { return decode_vec<3, float>(v); }); };
    std::vector<glm::vec3> const got = vec3s(s), expected = vec3s(r);
    std::string const head = fmt::format("case {}: vertex_normals on {}\n", k, mesh_text(mesh));
    if (got.size() != expected.size())
        return head + fmt::format("    {} normals, expected {} (one per position)", got.size(), expected.size());
    std::string wrong;
    int count = 0;
    for (std::size_t v = 0; v < got.size(); ++v)
        if (!close(got[v], expected[v], tolerance) && ++count <= 3)
            wrong += fmt::format("    vertex {} at {}: expected {}, got {}\n", v, show(mesh.position[v]), show(expected[v]),
                                 show(got[v]));
    if (count == 0)
        return std::nullopt;
    return head + fmt::format("    {} of {} normals differ\n", count, got.size()) + wrong;
}

std::optional<std::string> check_rings(int k, const TestMesh& mesh, const json& s, const json& r)
{
    if (s == r)
        return std::nullopt;
    std::string message = fmt::format("case {}: one_ring on {}\n", k, mesh_text(mesh));
    if (!s.is_array() || s.size() != r.size())
        return message + fmt::format("    {} lists, expected {} (one per vertex)", s.is_array() ? s.size() : 0, r.size());
    int shown = 0;
    for (std::size_t v = 0; v < r.size() && shown < 3; ++v)
        if (s[v] != r[v]) {
            message += fmt::format("    vertex {}: expected {}, got {}\n", v, r[v].dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), s[v].dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
            ++shown;
        }
    return message;
}

}  // namespace


Verdict judge_normals(const JudgeInput& input)
{
    for (RenderTest const& render : render_tests())
        if (render.name == input.test)
            return judge_render_image(render.mesh.label + " (" + render.name + "): " + render.shows, input);
    Test const& test = cases::find_test(tests(), input.test);
    double const tolerance = input.tolerance_or(1e-4);
    std::string notes;
    for (TestMesh const& mesh : test.meshes)
        if (inconsistently_oriented(mesh))
            notes += "note: " + mesh.label +
                     " is inconsistently oriented (an edge is traversed the same way by two triangles): its normals "
                     "follow the contract's arithmetic, they cannot all point outwards\n";
    Verdict verdict = judge_each_case(input, int(test.meshes.size()), [&](int k, const json& s, const json& r) {
        return test.function == Function::vertex_normals ? check_normals(k, test.meshes[k], s, r, tolerance)
                                                         : check_rings(k, test.meshes[k], s, r);
    });
    verdict.output = notes + verdict.output;
    return verdict;
}

}  // namespace grader
