#include "env_mapping_cases.hpp"

#include "cases/find_test.hpp"
#include "cases/seed.hpp"
#include "cases/variation.hpp"
#include "scenes/turned.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace grader::cases::env_mapping {

namespace {

using glm::vec3;

constexpr float glass = 1.5f;

// A direction at `degrees` from the normal (0, 0, 1), coming towards the surface, in the xz plane.
vec3 incoming(float degrees)
{
    float const a = glm::radians(degrees);
    return vec3(std::sin(a), 0, -std::cos(a));
}

Case call(std::string label, vec3 I, vec3 N, float eta = 1)
{
    Case c{std::move(label)};
    c.I = I;
    c.N = N;
    c.eta = eta;
    return c;
}

Case pixel(std::string label, glm::vec2 ndc, vec3 eye, vec3 target, float field_of_view, float aspect)
{
    Case c{std::move(label)};
    c.ndc = ndc;
    c.inverse_view_projection = inverse_view_projection(eye, target, field_of_view, aspect);
    return c;
}

// Drawn for each student (cases/seed.hpp): any direction and normal with the eye in front of the
// surface (n.i at most -0.2), lengths from 0.5 to 3, eta from 0.5 to 0.95 (into a denser medium:
// no total internal reflection).
std::vector<Case> drawn_refractions()
{
    Draw draw("env_mapping.refract_basic");
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    auto const direction = [&] {
        for (;;) {
            vec3 const v{in(-1, 1), in(-1, 1), in(-1, 1)};  // braces: drawn in this order
            if (glm::length(v) > 0.2f && glm::length(v) <= 1)
                return glm::normalize(v);
        }
    };
    std::vector<Case> cases;
    for (int k = 0; k < 2; ++k) {
        vec3 const N = direction();
        vec3 I;
        do
            I = direction();
        while (glm::dot(N, I) > -0.2f);
        float const length_I = in(0.5, 3), length_N = in(0.5, 3), eta = in(0.5, 0.95);
        cases.push_back(call("drawn for you", I * length_I, N * length_N, eta));
    }
    return cases;
}

std::vector<UnitTest> make_unit_tests()
{
    vec3 const n(0, 0, 1);
    float const critical = glm::degrees(std::asin(1 / glass));  // 41.8 degrees, glass into air
    return {
        {"reflect_basic", Function::reflected,
         {call("straight at the surface", incoming(0), n), call("at 30 degrees", incoming(30), n),
          call("at 60 degrees", incoming(60), n), call("a tilted normal", vec3(0.3f, -0.2f, -0.9f), glm::normalize(vec3(1, 1, 1)))}},
        {"reflect_not_normalised", Function::reflected,
         {call("I of length 5", 5.0f * incoming(40), n), call("N of length 0.1", incoming(40), 0.1f * n),
          call("both, N of length 7", 3.0f * incoming(20), 7.0f * glm::normalize(vec3(0.2f, 0, 1)))}},
        {"reflect_grazing", Function::reflected,
         {call("at 89.5 degrees", incoming(89.5f), n), call("at 89.9 degrees", incoming(89.9f), n)}},
        {"reflect_either_side", Function::reflected,
         {call("N towards the eye", incoming(35), n), call("N away from the eye", incoming(35), -n)}},
        {"refract_basic", Function::refracted,
         {call("air into glass, straight", incoming(0), n, 1 / glass), call("air into glass at 30 degrees", incoming(30), n, 1 / glass),
          call("air into glass at 60 degrees", incoming(60), n, 1 / glass), call("into water at 45 degrees", incoming(45), n, 1 / 1.33f),
          call("glass into air at 20 degrees", incoming(20), n, glass)}},
        {"refract_same_medium", Function::refracted,
         {call("eta 1: straight on", incoming(50), n, 1), call("eta 1, a tilted normal", vec3(1, -2, -3), vec3(0.3f, 0.5f, 1), 1)}},
        {"refract_not_normalised", Function::refracted,
         {call("I of length 4", 4.0f * incoming(30), n, 1 / glass), call("N of length 0.05", incoming(30), 0.05f * n, 1 / glass),
          call("both", 0.3f * incoming(50), 9.0f * n, 1 / 1.33f)}},
        {"refract_normal_away", Function::refracted,
         {call("N away from the eye, into glass", incoming(30), -n, 1 / glass),
          call("N away from the eye, out of glass", incoming(25), -n, glass)}},
        {"refract_total_internal", Function::refracted,
         {call("glass into air at 30 degrees (below the critical angle)", incoming(30), n, glass),
          call("glass into air at 45 degrees (beyond it)", incoming(45), n, glass),
          call("glass into air at 70 degrees", incoming(70), n, glass),
          call("just below the critical angle", incoming(critical - 1), n, glass),
          call("just beyond the critical angle", incoming(critical + 1), n, glass)}},
        {"refract_grazing", Function::refracted,
         {call("air into glass at 89.5 degrees", incoming(89.5f), n, 1 / glass),
          call("air into glass at 89.9 degrees", incoming(89.9f), n, 1 / glass)}},
        {"degenerate", Function::refracted,
         {call("a normal case beside them", incoming(30), n, 1 / glass), call("I of zero length", vec3(0), n, 1 / glass),
          call("N of zero length", incoming(30), vec3(0), 1 / glass), call("eta 0", incoming(30), n, 0),
          call("eta negative", incoming(30), n, -1.5f)}},
        {"skybox_direction", Function::skybox,
         {pixel("the centre, looking down -z", {0, 0}, vec3(0), vec3(0, 0, -1), 90, 1),
          pixel("the top right corner, looking down -z", {1, 1}, vec3(0), vec3(0, 0, -1), 90, 1),
          pixel("left of centre, looking along +x", {-0.5f, 0}, vec3(0), vec3(1, 0, 0), 60, 1),
          pixel("a wide image, looking up and sideways", {0.25f, -0.75f}, vec3(0), vec3(1, 2, 1), 45, 16.0f / 9.0f),
          pixel("an eye away from the origin (its translation left out)", {0.5f, 0.5f}, vec3(10, -4, 3), vec3(10, -4, 2), 60,
                1)}},
    };
}

std::vector<RenderTest> make_render_tests()
{
    return {
        {"render_skybox", "the skybox alone, looking at a corner of the cube: three faces meet without seams",
         Scene::skybox, {0, 0, 0}, {0.4f, 0.25f, -1}},
        {"render_mirror_sphere", "a mirror sphere: the environment reflected, upside down at the bottom",
         Scene::mirror_sphere, {0, 0.3f, 3}, {0, 0, 0}},
        {"render_glass_sphere", "a glass sphere (eta 1/1.5 on entry): the environment behind it, bent and flipped",
         Scene::glass_sphere, {0, 0.3f, 3}, {0, 0, 0}, 1 / glass},
    };
}

// Drawn for each student (cases/seed.hpp): the view turned by up to 15 degrees about the
// vertical and 8 about the horizontal: the skybox's direction about the eye, a sphere's eye
// about the sphere.
void move_view(RenderTest& test, Draw& draw)
{
    float const yaw = either_way(draw, 4, 15), pitch = float(draw.uniform(-8, 8));
    bool const skybox = test.scene == Scene::skybox;
    vec3 const centre = skybox ? test.eye : test.target;
    vec3& moved = skybox ? test.target : test.eye;
    vec3 const side = glm::cross(moved - centre, vec3(0, 1, 0));
    moved = turned(turned(moved, centre, side, pitch), centre, vec3(0, 1, 0), yaw);
}

// A case's numbers moved so that the answer changes beyond what a rotation of the public one
// gives (red team 8 mapped those back), keeping what the case is there for: I tilted by a drawn
// amount (cases/variation.hpp) that keeps its side of 90 degrees and of the critical angle (at
// most 0.5 degrees, a third of its distance to either end), the lengths of I and N each times a
// drawn 0.8 to 1.25 (a zero length stays zero), eta times 0.95 to 1.05 where neither a total
// internal reflection, the same medium nor a degenerate eta is tested; a pixel's position times
// 0.85 to 1 on each axis (the centre stays).
void jitter(Case& c, const std::string& test, Draw& draw)
{
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    c.I = tilted(c.I, c.N, 0.5f, draw);
    c.I *= in(0.8, 1.25);
    c.N *= in(0.8, 1.25);
    if (test != "refract_total_internal" && test != "refract_same_medium" && test != "degenerate")
        c.eta *= in(0.95, 1.05);
    c.ndc *= glm::vec2(in(0.85, 1), in(0.85, 1));
}

// Under a seed: every case's numbers moved (jitter), then I and N turned by a rotation that sends
// the axes to one another, none in place (cases/variation.hpp: the same angles, a total internal
// reflection stays one), a pixel's view turned with them (its direction turns).
void move_case(UnitTest& test, Draw& draw)
{
    Turn const turn = axes_turn(draw);
    for (Case& c : test.cases) {
        jitter(c, test.name, draw);
        c.I = turn(c.I), c.N = turn(c.N);
        c.inverse_view_projection = glm::mat4(turn.q) * c.inverse_view_projection;
        c.label = moved(c.label, "its numbers changed, " + turn.text);
    }
}

}  // namespace

glm::mat4 inverse_view_projection(glm::vec3 eye, glm::vec3 target, float field_of_view, float aspect)
{
    glm::mat4 const view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    glm::mat4 const rotation = glm::mat4(glm::mat3(view));
    return glm::inverse(glm::perspective(glm::radians(field_of_view), aspect, 0.1f, 100.0f) * rotation);
}

const std::vector<UnitTest>& unit_tests()
{
    return tests_for_seed<UnitTest>(
        "env_mapping", make_unit_tests, move_case, "refract_basic", &UnitTest::cases, drawn_refractions);
}

const std::vector<RenderTest>& render_tests()
{
    return tests_for_seed<RenderTest>("env_mapping", make_render_tests, move_view);
}

std::vector<std::string> test_names()
{
    return cases::test_names(unit_tests(), render_tests());
}

}  // namespace grader::cases::env_mapping
