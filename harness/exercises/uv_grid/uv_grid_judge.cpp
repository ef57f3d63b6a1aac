#include "judge/render_judge.hpp"
#include "judge/verdict.hpp"

#include "cases/find_test.hpp"
#include "exercises/uv_grid/uv_grid_cases.hpp"
#include "judge/show.hpp"

#include <fmt/format.h>

namespace grader {

namespace {

using namespace cases::uv_grid;

struct MeshValues {
    std::vector<glm::vec3> position, normal;
    std::vector<glm::vec2> uv;
    std::vector<glm::uvec3> connectivity;
};

MeshValues mesh_of(const json& j)
{
    if (!j.is_object())
        throw DecodeError("expected a mesh");
    auto const v3 = [](const json& v) { return decode_vec<3, float>(v); };
    auto const v2 = [](const json& v) { return decode_vec<2, float>(v); };
    auto const triangle = [](const json& v) { return glm::uvec3(decode_vec<3, int>(v)); };
    return {decode_vector(j.at("position"), v3), decode_vector(j.at("normal"), v3), decode_vector(j.at("uv"), v2),
            decode_vector(j.at("connectivity"), triangle)};
}

template <class T, class Show>
std::optional<std::string> compare(const std::string& field, const std::vector<T>& got, const std::vector<T>& expected,
                                   double tolerance, Show show_value)
{
    if (got.size() != expected.size())
        return fmt::format("    {}: {} entries, expected {}\n", field, got.size(), expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
        bool same;
        if constexpr (std::is_same_v<T, glm::uvec3>)
            same = got[k] == expected[k];
        else
            same = close(got[k], expected[k], tolerance);
        if (!same)
            return fmt::format("    {}[{}]: expected {}, got {}\n", field, k, show_value(expected[k]), show_value(got[k]));
    }
    return std::nullopt;
}

std::string show_triangle(glm::uvec3 t) { return fmt::format("{{{}, {}, {}}}", t.x, t.y, t.z); }

}  // namespace


Verdict judge_uv_grid(const JudgeInput& input)
{
    for (RenderTest const& render : render_tests())
        if (render.name == input.test)
            return judge_render_image(fmt::format("parametric_grid({}, Nu={}, Nv={}) ({}): {}", render.grid.surface.name,
                                                  render.grid.Nu, render.grid.Nv, render.name, render.shows),
                                      input);
    Test const& test = cases::find_test(tests(), input.test);
    double const tolerance = input.tolerance_or(1e-4);
    return judge_each_case(input, int(test.grids.size()), [&](int k, const json& s, const json& r) -> std::optional<std::string> {
        Grid const& grid = test.grids[k];
        MeshValues const got = mesh_of(s), expected = mesh_of(r);
        std::string problems;
        auto const add = [&](std::optional<std::string> p) {
            if (p)
                problems += *p;
        };
        if (test.fields & positions) {
            add(compare("position", got.position, expected.position, tolerance, [](glm::vec3 v) { return show(v); }));
            add(compare("uv", got.uv, expected.uv, tolerance, [](glm::vec2 v) { return show(v); }));
            if (got.connectivity.size() != expected.connectivity.size())
                problems += fmt::format("    {} triangles, expected {} (two per cell)\n", got.connectivity.size(),
                                        expected.connectivity.size());
        }
        if (test.fields & triangles)
            add(compare("connectivity", got.connectivity, expected.connectivity, 0, show_triangle));
        if (test.fields & normals)
            add(compare("normal", got.normal, expected.normal, tolerance, [](glm::vec3 v) { return show(v); }));
        if ((test.fields & orientation) && grid.surface.outward && got.normal.size() == expected.position.size())
            for (std::size_t v = 0; v < got.normal.size(); ++v)
                if (expected.normal[v] != glm::vec3(0.0f) &&  // a pole vertex whose only triangle has zero area
                    !(glm::dot(got.normal[v], grid.surface.outward(expected.position[v])) > 0)) {
                    problems += fmt::format("    normal[{}] = {} at {} does not point outwards (the triangles' order?)\n", v,
                                            show(got.normal[v]), show(expected.position[v]));
                    break;
                }
        if (problems.empty())
            return std::nullopt;
        return fmt::format("case {}: parametric_grid({}, Nu={}, Nv={})\n{}", k, grid.surface.name, grid.Nu, grid.Nv, problems);
    });
}

}  // namespace grader
