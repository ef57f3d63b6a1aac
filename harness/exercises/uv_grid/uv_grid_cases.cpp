#include "uv_grid_cases.hpp"

#include "cases/find_test.hpp"
#include "cases/seed.hpp"
#include "cases/variation.hpp"

#include <cmath>

namespace grader::cases::uv_grid {

namespace {

using glm::vec3;

float const pi = 3.14159265358979f;

Surface shaped(std::string name, Shape shape, std::array<float, 6> numbers = {})
{
    Surface s{std::move(name), shape, numbers};
    surface_functions(s);
    return s;
}

// Parametrised so that the notes' triangle order, with normals along S_u x S_v, faces outwards.
Surface sphere() { return shaped("the unit sphere", Shape::sphere); }
Surface cylinder() { return shaped("a cylinder of radius 1, height 2", Shape::cylinder); }
Surface torus() { return shaped("a torus R = 1, r = 0.35", Shape::torus); }
Surface terrain() { return shaped("a terrain z = 0.3 sin(3x) cos(2y)", Shape::terrain); }
Surface plane() { return shaped("the plane S(u, v) = (u, v, 0)", Shape::plane); }

// Drawn for each student (cases/seed.hpp): terrains z = a sin(b x + c) cos(d y) over [-2, 2]^2 at
// most, on grids of 2x2 to 9x9 vertices.
std::vector<Grid> drawn_grids()
{
    Draw draw("uv_grid.counts_and_layout");
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    std::vector<Grid> grids;
    for (int k = 0; k < 2; ++k) {
        std::array<float, 6> const c{in(0.5, 2), in(0.5, 2), in(0.1, 0.5), in(1, 4), in(0, 2 * pi), in(1, 4)};
        int const Nu = draw.integer(2, 9), Nv = draw.integer(2, 9);
        grids.push_back({shaped("a terrain drawn for you", Shape::drawn_terrain, c), Nu, Nv});
    }
    return grids;
}

std::vector<Test> make_tests()
{
    return {
        {"counts_and_layout", {{plane(), 2, 2}, {plane(), 5, 3}, {terrain(), 3, 7}}, positions},
        {"triangle_order", {{plane(), 3, 3}, {terrain(), 4, 6}}, triangles},
        {"sphere", {{sphere(), 16, 9}}, positions | normals | orientation},
        {"cylinder", {{cylinder(), 12, 4}}, positions | normals | orientation},
        {"torus", {{torus(), 14, 8}}, positions | normals},
        {"terrain", {{terrain(), 9, 9}}, positions | normals},
        {"degenerate_sizes", {{plane(), 1, 5}, {plane(), 4, 1}, {plane(), 0, 0}, {plane(), -3, 4}, {plane(), 2, 2}}, positions},
    };
}

MeshView textured(glm::vec3 eye, glm::vec3 light)
{
    MeshView view;
    view.shading = MeshShading::textured;
    view.eye = eye;
    view.up = {0, 0, 1};
    view.light = light;
    return view;
}

// Under a seed: every surface turned by a rotation that sends the axes to one another, none in
// place (cases/variation.hpp: a rotation, so what faced outwards still does), S(u, v) and its
// outward direction with it. The triangles do not turn: where they are judged, the grid grows by
// 1 to 3 vertices each way.
void move(Test& test, Draw& draw)
{
    Turn const turn = axes_turn(draw);
    glm::ivec2 const growth{draw.integer(1, 3), draw.integer(1, 3)};
    for (Grid& grid : test.grids) {
        Surface& s = grid.surface;
        s.name = moved(s.name, turn.text);
        if (test.fields & triangles) {
            grid.Nu += growth.x;
            grid.Nv += growth.y;
        }
        s.turn = turn.q * s.turn;
        surface_functions(s);
    }
}

}  // namespace

void surface_functions(Surface& s)
{
    std::function<vec3(float, float)> S;
    std::function<vec3(vec3)> outward;
    switch (s.shape) {
    case Shape::plane: S = [](float u, float v) { return vec3(u, v, 0); }; break;
    case Shape::sphere:
        S = [](float u, float v) {
            return vec3(std::sin(pi * v) * std::cos(2 * pi * u), std::sin(pi * v) * std::sin(2 * pi * u), -std::cos(pi * v));
        };
        outward = [](vec3 p) { return p; };
        break;
    case Shape::cylinder:
        S = [](float u, float v) { return vec3(std::cos(2 * pi * u), std::sin(2 * pi * u), 2 * v - 1); };
        outward = [](vec3 p) { return vec3(p.x, p.y, 0); };
        break;
    case Shape::torus:
        S = [](float u, float v) {
            float const ring = 1 + 0.35f * std::cos(2 * pi * v);
            return vec3(ring * std::cos(2 * pi * u), ring * std::sin(2 * pi * u), 0.35f * std::sin(2 * pi * v));
        };
        break;
    case Shape::terrain:
        S = [](float u, float v) {
            float const x = 2 * u - 1, y = 2 * v - 1;
            return vec3(x, y, 0.3f * std::sin(3 * x) * std::cos(2 * y));
        };
        break;
    case Shape::drawn_terrain:
        S = [c = s.numbers](float u, float v) {
            float const x = c[0] * (2 * u - 1), y = c[1] * (2 * v - 1);
            return vec3(x, y, c[2] * std::sin(c[3] * x + c[4]) * std::cos(c[5] * y));
        };
        break;
    }
    if (s.turn == glm::mat3(1.0f)) {
        s.S = S;
        s.outward = outward;
        return;
    }
    s.S = [q = s.turn, S](float u, float v) { return q * S(u, v); };
    s.outward = outward ? [q = s.turn, outward](vec3 p) { return q * outward(glm::transpose(q) * p); }
                        : std::function<vec3(vec3)>{};
}

void to_json(nlohmann::json& j, const Surface& s) { j = {{"shape", s.shape}, {"numbers", s.numbers}, {"turn", s.turn}}; }
void from_json(const nlohmann::json& j, Surface& s)
{
    j.at("shape").get_to(s.shape);
    j.at("numbers").get_to(s.numbers);
    j.at("turn").get_to(s.turn);
    surface_functions(s);
}

const std::vector<RenderTest>& render_tests()
{
    return tests_for_seed<RenderTest>("uv_grid", [] { return std::vector<RenderTest>{
        {"render_sphere", "the checker on your sphere grid: the squares shrink towards the poles", {sphere(), 24, 13},
         textured({0.6f, -3.0f, 1.4f}, {-2, -3, 4})},
        {"render_cylinder", "the checker on your cylinder", {cylinder(), 24, 4}, textured({1.0f, -4.0f, 2.0f}, {-2, -4, 4})},
        {"render_torus", "the checker on your torus", {torus(), 32, 16}, textured({0.5f, -2.6f, 2.2f}, {-2, -3, 4})},
        {"render_terrain", "the checker on your terrain", {terrain(), 16, 16}, textured({0.2f, -2.6f, 2.2f}, {-1, -2, 4})},
    }; }, [](RenderTest& test, Draw& draw) { turn_view(test.view, draw); });
}

std::vector<std::string> test_names() { return cases::test_names(tests(), render_tests()); }

const std::vector<Test>& tests()
{
    return tests_for_seed<Test>("uv_grid", make_tests, move, "counts_and_layout", &Test::grids, drawn_grids);
}

}  // namespace grader::cases::uv_grid
