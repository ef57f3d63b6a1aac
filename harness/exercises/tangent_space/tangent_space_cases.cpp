#include "tangent_space_cases.hpp"

#include "cases/find_test.hpp"
#include "cases/seed.hpp"
#include "cases/variation.hpp"

#include "scenes/grid.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace grader::cases::tangent_space {

namespace {

using glm::vec2;
using glm::vec3;

float const pi = 3.14159265358979f;

vec3 on_sphere(float u, float v)
{
    return {std::sin(pi * v) * std::cos(2 * pi * u), std::sin(pi * v) * std::sin(2 * pi * u), -std::cos(pi * v)};
}

// A grid with its normals given, uv = (u, v) scaled by uv_scale and shifted by uv_offset.
TangentMesh grid(std::string label, int Nu, int Nv, const std::function<vec3(float, float)>& S,
                 const std::function<vec3(vec3)>& normal, vec2 uv_scale = vec2(1), vec2 uv_offset = vec2(0))
{
    GridMesh const g = grid_mesh(S, Nu, Nv);
    TangentMesh mesh{std::move(label), g.position, {}, {}, g.connectivity, {}};
    for (std::size_t k = 0; k < g.position.size(); ++k) {
        mesh.normal.push_back(normal(g.position[k]));
        mesh.uv.push_back(uv_offset + uv_scale * g.uv[k]);
    }
    return mesh;
}

// b's vertices after a's, in one mesh.
TangentMesh join(std::string label, TangentMesh a, const TangentMesh& b)
{
    unsigned const offset = unsigned(a.position.size());
    a.label = std::move(label);
    a.position.insert(a.position.end(), b.position.begin(), b.position.end());
    a.normal.insert(a.normal.end(), b.normal.begin(), b.normal.end());
    a.uv.insert(a.uv.end(), b.uv.begin(), b.uv.end());
    for (glm::uvec3 t : b.connectivity)
        a.connectivity.push_back(t + glm::uvec3(offset));
    for (int v : b.free_vertices)
        a.free_vertices.push_back(v + int(offset));
    return a;
}

vec3 up(vec3) { return {0, 0, 1}; }

TangentMesh plane(int n, float repeat)
{
    return grid("a plane grid, uv = (x, y)", n, n, [](float u, float v) { return vec3(u, v, 0); }, up, vec2(repeat));
}

// Two islands side by side: the second's u runs backwards (a mirrored copy of the first).
TangentMesh mirrored_islands()
{
    TangentMesh const left = grid("left", 3, 3, [](float u, float v) { return vec3(u, v, 0); }, up);
    TangentMesh const right = grid("right", 3, 3, [](float u, float v) { return vec3(1 + u, v, 0); }, up, vec2(-1, 1), vec2(1, 0));
    return join("two islands, the second mirrored in u", left, right);
}

TangentMesh sphere_band()
{
    return grid("a sphere band, latitudes 27 to 153 degrees (a seam, no pole)", 16, 7,
                [](float u, float v) { return on_sphere(u, 0.15f + 0.7f * v); }, [](vec3 p) { return p; });
}

TangentMesh sphere_with_poles()
{
    TangentMesh mesh = grid("a sphere grid with its poles", 12, 7, on_sphere, [](vec3 p) { return p; });
    for (int v = 0; v < int(mesh.position.size()); ++v)
        if (std::abs(mesh.position[v].z) > 0.99f)
            mesh.free_vertices.push_back(v);  // the poles' triangles have no area
    return mesh;
}

// Vertices 0-3: two triangles whose uvs are all equal; 4-6: a triangle whose uvs are collinear;
// 7-9: a valid triangle.
TangentMesh degenerate_uvs()
{
    TangentMesh mesh{"equal and collinear uvs beside a valid triangle", {}, {}, {}, {}, {0, 1, 2, 3, 4, 5, 6}};
    mesh.position = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {3, 0, 0}, {2, 1, 0}, {4, 0, 0}, {5, 0, 0}, {4, 1, 0}};
    mesh.uv = {{0.3f, 0.3f}, {0.3f, 0.3f}, {0.3f, 0.3f}, {0.3f, 0.3f}, {0, 0}, {0.5f, 0.5f}, {1, 1}, {0, 0}, {1, 0}, {0, 1}};
    mesh.normal.assign(mesh.position.size(), vec3(0, 0, 1));
    mesh.connectivity = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {7, 8, 9}};
    return mesh;
}

TriangleCase triangle(std::string label, vec3 p0, vec3 p1, vec3 p2, vec2 uv0, vec2 uv1, vec2 uv2)
{
    return {std::move(label), p0, p1, p2, uv0, uv1, uv2};
}

// Drawn for each student (cases/seed.hpp): triangles anywhere in [-2, 2]^3 and uvs anywhere in
// [0, 1]^2, neither thin (twice its area at least 0.2 of its longest edge squared).
std::vector<TriangleCase> drawn_triangles()
{
    Draw draw("tangent_space.triangle_tangent");
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    auto const point = [&] { return vec3{in(-2, 2), in(-2, 2), in(-2, 2)}; };
    auto const uv = [&] { return vec2{in(0, 1), in(0, 1)}; };
    std::vector<TriangleCase> cases;
    while (cases.size() < 2) {
        vec3 const p0 = point(), p1 = point(), p2 = point();
        vec2 const uv0 = uv(), uv1 = uv(), uv2 = uv();
        vec3 const e0 = p0 - p1, e2 = p2 - p1;
        vec2 const d0 = uv0 - uv1, d2 = uv2 - uv1;
        float const longest = std::max({glm::length(e0), glm::length(e2), glm::length(e2 - e0)});
        float const longest_uv = std::max({glm::length(d0), glm::length(d2), glm::length(d2 - d0)});
        if (glm::length(glm::cross(e0, e2)) >= 0.2f * longest * longest &&
            std::abs(d0.x * d2.y - d2.x * d0.y) >= 0.2f * longest_uv * longest_uv)
            cases.push_back(triangle("drawn for you", p0, p1, p2, uv0, uv1, uv2));
    }
    return cases;
}

std::vector<Test> make_tests()
{
    vec3 const o(0), x(1, 0, 0), y(0, 1, 0);
    vec3 const t = glm::normalize(vec3(1, 1, 0)), b = glm::normalize(vec3(-1, 1, 1));
    MapCase const identity{"identity frame", x, y, vec3(0, 0, 1), vec3(0.5f, 0.5f, 1)};
    return {
        {"triangle_tangent",
         Function::triangle_tangent,
         {triangle("uv along x and y", x, o, y, {1, 0}, {0, 0}, {0, 1}),
          triangle("uv scaled by 3 (T stays unit)", x, o, y, {3, 0}, {0, 0}, {0, 3}),
          triangle("uv turned by 90 degrees", x, o, y, {0, 1}, {0, 0}, {-1, 0}),
          triangle("a triangle in 3D", {1, 2, 0.5f}, {0, 0, 0}, {-1, 1, 2}, {0.7f, 0.2f}, {0.1f, 0.1f}, {0.3f, 0.9f})},
         {},
         {}},
        {"triangle_tangent_mirrored",
         Function::triangle_tangent,
         {triangle("u mirrored: T turns around, B does not", x, o, y, {0, 0}, {1, 0}, {1, 1}),
          triangle("v mirrored", x, o, y, {1, 1}, {0, 1}, {0, 0})},
         {},
         {}},
        {"triangle_tangent_degenerate",
         Function::triangle_tangent,
         {triangle("all three uvs equal", x, o, y, {0.4f, 0.4f}, {0.4f, 0.4f}, {0.4f, 0.4f}),
          triangle("uvs distinct but collinear (no edge is zero)", x, o, y, {1, 1}, {0, 0}, {0.5f, 0.5f}),
          triangle("positions collinear", x, o, 2.0f * x, {1, 0}, {0, 0}, {0, 1}),
          triangle("a thin uv triangle (valid)", x, o, y, {1, 0}, {0, 0}, {0.5f, 0.01f})},
         {},
         {}},
        {"vertex_tangents_plane", Function::vertex_tangents, {}, {plane(4, 1)}, {}},
        {"vertex_tangents_mirrored", Function::vertex_tangents, {}, {mirrored_islands()}, {}},
        {"vertex_tangents_sphere", Function::vertex_tangents, {}, {sphere_band()}, {}},
        {"vertex_tangents_poles", Function::vertex_tangents, {}, {sphere_with_poles()}, {}},
        {"vertex_tangents_degenerate_uvs", Function::vertex_tangents, {}, {degenerate_uvs()}, {}},
        {"normal_from_map",
         Function::normal_from_map,
         {},
         {},
         {identity, {"identity frame, the texel (1, 0.5, 0.5)", x, y, vec3(0, 0, 1), vec3(1, 0.5f, 0.5f)},
          {"a turned frame", y, vec3(0, 0, 1), x, vec3(0.7f, 0.4f, 0.9f)},
          {"a mirrored frame (B = -cross(N, T))", x, -y, vec3(0, 0, 1), vec3(0.5f, 0.8f, 0.8f)},
          {"an oblique frame, a texel off unit length", t, b, glm::normalize(glm::cross(t, b)), vec3(0.6f, 0.6f, 0.7f)}}},
    };
}

MeshView normal_mapped(vec3 eye, vec3 light)
{
    MeshView view;
    view.shading = MeshShading::normal_mapped;
    view.eye = eye;
    view.up = {0, 0, 1};
    view.light = light;
    return view;
}

// A drawn map of the uvs: a turn by up to 0.3 radians after each axis scaled by 0.7 to 1.4, then
// a shift. Its determinant is positive: a mirrored island stays mirrored and the other not; equal
// uvs stay equal, collinear ones collinear. Not a similarity: the tangents change otherwise than
// the surface does, so a public answer turned is no answer (red team 8 mapped those back).
struct UvMap {
    glm::mat2 linear;
    vec2 shift;
    vec2 operator()(vec2 uv) const { return linear * uv + shift; }
};

UvMap drawn_uv_map(Draw& draw)
{
    float const angle = float(draw.uniform(-0.3, 0.3)), c = std::cos(angle), s = std::sin(angle);
    glm::mat2 const scale(float(draw.uniform(0.7, 1.4)), 0, 0, float(draw.uniform(0.7, 1.4)));
    return {glm::mat2(c, s, -s, c) * scale, {float(draw.uniform(-0.5, 0.5)), float(draw.uniform(-0.5, 0.5))}};
}

// A texel's channels each times 0.85 to 1.15, kept in [0, 1].
vec3 moved_texel(vec3 rgb, Draw& draw)
{
    for (int k = 0; k < 3; ++k)
        rgb[k] = std::clamp(rgb[k] * float(draw.uniform(0.85, 1.15)), 0.0f, 1.0f);
    return rgb;
}

// Under a seed: the uvs of every case mapped (drawn_uv_map), a texel's channels moved, then every
// position, normal and frame turned by a rotation that sends the axes to one another, none in
// place (cases/variation.hpp: the coordinates exact; a mirrored island stays mirrored, collinear
// positions collinear).
void move(Test& test, Draw& draw)
{
    Turn const turn = axes_turn(draw);
    UvMap const uv_map = drawn_uv_map(draw);
    for (TriangleCase& c : test.triangles) {
        c.p0 = turn(c.p0), c.p1 = turn(c.p1), c.p2 = turn(c.p2);
        c.uv0 = uv_map(c.uv0), c.uv1 = uv_map(c.uv1), c.uv2 = uv_map(c.uv2);
        c.label = moved(c.label, "its uvs mapped, " + turn.text);
    }
    for (TangentMesh& mesh : test.meshes) {
        for (vec3& p : mesh.position)
            p = turn(p);
        for (vec3& n : mesh.normal)
            n = turn(n);
        for (vec2& uv : mesh.uv)
            uv = uv_map(uv);
        mesh.label = moved(mesh.label, "its uvs mapped, " + turn.text);
    }
    for (MapCase& c : test.maps) {
        c.T = turn(c.T), c.B = turn(c.B), c.N = turn(c.N);
        c.rgb = moved_texel(c.rgb, draw);
        c.label = moved(c.label, "the texel changed, " + turn.text);
    }
}

}  // namespace


int Test::case_count() const
{
    return int(function == Function::triangle_tangent ? triangles.size()
               : function == Function::vertex_tangents ? meshes.size()
                                                       : maps.size());
}

const std::vector<Test>& tests()
{
    return tests_for_seed<Test>(
        "tangent_space", make_tests, move, "triangle_tangent", &Test::triangles, drawn_triangles);
}

const std::vector<RenderTest>& render_tests()
{
    // drawn for each student: the view turned (cases/variation.hpp turn_view)
    return tests_for_seed<RenderTest>("tangent_space", [] {
        TangentMesh wall = grid("a brick wall", 6, 6, [](float u, float v) { return vec3(2 * u - 1, 2 * v - 1, 0); }, up, vec2(2));
        MeshView wall_view = normal_mapped({0.4f, -1.6f, 2.2f}, {-1.5f, -0.5f, 1.2f});
        wall_view.up = {0, 1, 0};
        TangentMesh const front = grid("front", 9, 9, [](float u, float v) { return on_sphere(0.5f * u, 0.1f + 0.8f * v); },
                                       [](vec3 p) { return p; }, vec2(2, 2));
        TangentMesh const back = grid("back", 9, 9, [](float u, float v) { return on_sphere(0.5f + 0.5f * u, 0.1f + 0.8f * v); },
                                      [](vec3 p) { return p; }, vec2(-2, 2), vec2(2, 0));
        return std::vector<RenderTest>{
            {"render_brick_wall", "a normal-mapped brick wall lit from the left", wall, wall_view},
            {"render_mirrored_sphere", "a normal-mapped sphere whose second half mirrors the first's uvs",
             join("a sphere of two islands, the second mirrored", front, back), normal_mapped({2.6f, 0.9f, 0.6f}, {2.5f, 2.5f, 2.5f})},
        };
    }, [](RenderTest& test, Draw& draw) { turn_view(test.view, draw); });
}

std::vector<std::string> test_names() { return cases::test_names(tests(), render_tests()); }

}  // namespace grader::cases::tangent_space
