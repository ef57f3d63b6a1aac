#include "phong_cases.hpp"

#include "cases/find_test.hpp"
#include "cases/seed.hpp"
#include "cases/variation.hpp"
#include "scenes/turned.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace grader::cases::phong {

namespace {

using glm::vec3;

vec3 unit(vec3 v) { return glm::normalize(v); }
vec3 at_angle(float degrees) { return vec3(std::sin(glm::radians(degrees)), 0, std::cos(glm::radians(degrees))); }

Case shading(std::string label, vec3 N, vec3 L, vec3 V, float ka, float kd, float ks, float shininess,
             vec3 light_color = vec3(1.0f), vec3 albedo = vec3(0.9f, 0.4f, 0.2f))
{
    Case c{std::move(label)};
    c.N = N;
    c.L = L;
    c.V = V;
    c.ka = ka;
    c.kd = kd;
    c.ks = ks;
    c.shininess = shininess;
    c.light_color = light_color;
    c.albedo = albedo;
    return c;
}

Case factor(std::string label, float distance, float limit)
{
    Case c{std::move(label)};
    c.distance = distance;
    c.limit = limit;
    return c;
}

Case fogged(std::string label, vec3 color, float distance, float d_fog, vec3 fog_color)
{
    Case c = factor(std::move(label), distance, d_fog);
    c.color = color;
    c.fog_color = fog_color;
    return c;
}

Case banded(std::string label, vec3 color, float levels)
{
    Case c{std::move(label)};
    c.color = color;
    c.levels = levels;
    return c;
}

// Drawn for each student (cases/seed.hpp): any unit normal, the light and the viewer in front
// of the surface (n.u_l and n.u_v at least 0.2), coefficients and colours anywhere in their ranges,
// shininess from 2 to 64.
std::vector<Case> drawn_shadings()
{
    Draw draw("phong.phong_all_terms");
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    auto const direction = [&] {
        for (;;) {
            vec3 const v{in(-1, 1), in(-1, 1), in(-1, 1)};  // braces: drawn in this order
            if (glm::length(v) > 0.2f && glm::length(v) <= 1)
                return unit(v);
        }
    };
    auto const in_front_of = [&](vec3 N) {
        for (;;) {
            vec3 const v = direction();
            if (glm::dot(N, v) >= 0.2f)
                return v;
        }
    };
    std::vector<Case> cases;
    for (int k = 0; k < 2; ++k) {
        vec3 const N = direction(), L = in_front_of(N), V = in_front_of(N);
        float const ka = in(0, 0.3), kd = in(0.2, 0.9), ks = in(0.2, 0.9), shininess = in(2, 64);
        vec3 const light_color{in(0.3, 1), in(0.3, 1), in(0.3, 1)}, albedo{in(0.1, 1), in(0.1, 1), in(0.1, 1)};
        cases.push_back(shading("drawn for you", N, L, V, ka, kd, ks, shininess, light_color, albedo));
    }
    return cases;
}

std::vector<UnitTest> make_unit_tests()
{
    vec3 const n(0, 0, 1), warm(1.0f, 0.9f, 0.7f), red(1, 0, 0);
    vec3 const mirror_of_60 = at_angle(-60);  // the reflection of at_angle(60) about n
    return {
        {"phong_ambient", Function::phong,
         {shading("ambient only, coloured light", n, at_angle(30), n, 0.3f, 0, 0, 1, warm),
          shading("ambient only, light behind", n, at_angle(120), n, 0.5f, 0, 0, 1, vec3(0.2f, 1, 0.5f))}},
        {"phong_diffuse", Function::phong,
         {shading("light along the normal", n, n, n, 0, 0.8f, 0, 1),
          shading("light at 60 degrees", n, at_angle(60), n, 0, 0.8f, 0, 1, warm),
          shading("light at 85 degrees", n, at_angle(85), at_angle(-20), 0, 1, 0, 1),
          shading("tilted normal", unit(vec3(1, 1, 1)), unit(vec3(1, 2, 3)), n, 0, 0.6f, 0, 1)}},
        {"phong_specular", Function::phong,
         {shading("viewer on the mirror direction", n, at_angle(60), mirror_of_60, 0, 0, 0.9f, 16),
          shading("viewer 10 degrees off the mirror direction", n, at_angle(60), at_angle(-50), 0, 0, 0.9f, 16),
          shading("white highlight on a red surface", n, at_angle(40), at_angle(-30), 0, 0, 1, 8, vec3(1.0f), red),
          shading("viewer past the mirror direction by 100 degrees", n, at_angle(30), at_angle(70), 0, 0, 1, 4)}},
        {"phong_light_behind", Function::phong,
         {shading("light behind the surface, viewer on its mirror direction", n, at_angle(120), at_angle(-120), 0.2f,
                  0.7f, 0.9f, 8),
          shading("light behind, viewer in front", n, vec3(0, 0, -1), n, 0.25f, 0.8f, 0.5f, 2),
          shading("light grazing from behind", n, at_angle(91), at_angle(-60), 0.1f, 1, 1, 1)}},
        {"phong_all_terms", Function::phong,
         {shading("the three terms", unit(vec3(0.2f, 0.3f, 1)), unit(vec3(1, 1, 2)), unit(vec3(-1, 0.5f, 2)), 0.1f, 0.6f,
                  0.5f, 24, warm),
          shading("the three terms, other colours", unit(vec3(0, 1, 1)), unit(vec3(0, 1, 0.2f)), unit(vec3(0, 0.3f, 1)),
                  0.2f, 0.5f, 0.8f, 64, vec3(0.4f, 0.6f, 1), vec3(0.2f, 0.9f, 0.3f))}},
        {"phong_extremes", Function::phong,
         {shading("shininess 1", n, at_angle(45), at_angle(-30), 0.1f, 0.5f, 0.8f, 1),
          shading("shininess 1000, on the mirror direction", n, at_angle(45), at_angle(-45), 0.1f, 0.5f, 0.8f, 1000),
          shading("shininess 1000, 5 degrees off", n, at_angle(45), at_angle(-40), 0.1f, 0.5f, 0.8f, 1000),
          shading("viewer at the light (V = L)", n, at_angle(30), at_angle(30), 0.1f, 0.5f, 0.8f, 16),
          shading("light grazing from the front", n, at_angle(89), at_angle(-89), 0.1f, 0.5f, 0.8f, 4)}},
        {"attenuation", Function::attenuation,
         {factor("at the light", 0, 4), factor("a quarter of the way", 1, 4), factor("halfway", 2, 4),
          factor("at d_att", 4, 4), factor("beyond d_att", 9, 4)}},
        {"fog", Function::fog,
         {fogged("at the eye", vec3(0.9f, 0.2f, 0.1f), 0, 10, vec3(0.7f)),
          fogged("a quarter of the way", vec3(0.9f, 0.2f, 0.1f), 2.5f, 10, vec3(0.7f)),
          fogged("three quarters", vec3(0.1f, 0.5f, 0.9f), 7.5f, 10, vec3(1, 1, 0)),
          fogged("beyond d_fog", vec3(0.1f, 0.5f, 0.9f), 30, 10, vec3(0.6f, 0.7f, 0.8f))}},
        {"toon", Function::toon,
         {banded("4 levels", vec3(0.1f, 0.3f, 0.6f), 4), banded("4 levels, near the band edges", vec3(0.24f, 0.26f, 0.99f), 4),
          banded("3 levels", vec3(0.2f, 0.5f, 0.8f), 3), banded("1 level", vec3(0.5f, 0.99f, 1.0f), 1),
          banded("8 levels", vec3(0.05f, 0.55f, 0.95f), 8)}},
    };
}

Scene sphere(Shading shading)
{
    Scene scene;
    scene.shading = shading;
    return scene;
}

std::vector<RenderTest> make_render_tests()
{
    Scene lights = sphere(Shading::phong);
    lights.lights = {{{-3, 1, 3}, {0.9f, 0.2f, 0.2f}}, {{3, 1, 3}, {0.2f, 0.9f, 0.2f}}, {{0, -3, 3}, {0.3f, 0.3f, 1.0f}}};
    lights.material.albedo = vec3(0.8f);

    Scene attenuated;  // a plane seen from above, a light just over it: the falloff is a disc
    attenuated.mesh = MeshKind::plane;
    attenuated.mesh_resolution = 8;
    attenuated.eye = {0, 2.6f, 0.01f};
    attenuated.lights = {{{0.3f, 0.5f, 0.2f}, {1, 1, 1}}};
    attenuated.material = {vec3(0.9f, 0.8f, 0.5f), 0.2f, 0.8f, 0.3f, 8};
    attenuated.attenuation_distance = 1.6f;

    Scene fogged;  // a long plane receding from the eye: the fog thickens with distance
    fogged.mesh = MeshKind::plane;
    fogged.mesh_resolution = 8;
    fogged.model = glm::scale(glm::translate(glm::mat4(1.0f), vec3(0, -1, -8)), vec3(4, 1, 10));
    fogged.eye = {0, 0, 2};
    fogged.target = {0, -1, -6};
    fogged.lights = {{{0, 6, -4}, {1, 1, 1}}};
    fogged.material = {vec3(0.3f, 0.6f, 0.3f), 0.3f, 0.7f, 0.0f, 1};
    fogged.fog_distance = 14;

    Scene toon = sphere(Shading::phong);
    toon.toon_levels = 4;

    return {
        {"render_flat", "flat shading: one colour per face, from its centre and its normal", sphere(Shading::flat)},
        {"render_gouraud", "Gouraud shading: colours computed at the vertices and interpolated", sphere(Shading::gouraud)},
        {"render_phong", "Phong shading: the normal interpolated, the colour computed per fragment", sphere(Shading::phong)},
        {"render_lights", "three coloured lights, their contributions summed", lights},
        {"render_attenuation", "a light close to a plane, its colour attenuated with distance", attenuated},
        {"render_fog", "a plane receding into fog", fogged},
        {"render_toon", "toon shading with 4 levels", toon},
    };
}

// Drawn for each student (cases/seed.hpp): the eye turned about the vertical through the target
// by up to 12 degrees, each light by up to 30, and a sphere about its axis by up to 30 (its facets
// move with it, which flat shading shows); d_fog and d_att times 0.8 to 1.25.
void move_scene(RenderTest& test, Draw& draw)
{
    Scene& s = test.scene;
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    vec3 const vertical(0, 1, 0);
    s.eye = turned(s.eye, s.target, vertical, either_way(draw, 4, 12));
    for (Light& light : s.lights)
        light.position = turned(light.position, s.target, vertical, either_way(draw, 10, 30));
    if (s.mesh == MeshKind::sphere)
        s.model = glm::rotate(s.model, glm::radians(in(-30, 30)), vertical);
    s.fog_distance *= in(0.8, 1.25);  // the fog's plane barely changes with the view (red team 9)
    s.attenuation_distance *= in(0.8, 1.25);
}

// A ratio distance / limit moved by a drawn amount on its own side of 1 (0 and 1 stay: at the
// light, at the limit).
float moved_ratio(float ratio, Draw& draw)
{
    if (ratio <= 0 || ratio == 1)
        return ratio;
    return ratio < 1 ? float(std::min(0.95, ratio * draw.uniform(0.7, 1.3))) : float(ratio * draw.uniform(1.1, 1.6));
}

// A toon colour's channels each moved to a drawn band of the same number of levels, at the same
// place within it (near an edge stays near it); 0 and 1 stay.
vec3 moved_bands(vec3 color, float levels, Draw& draw)
{
    for (int k = 0; k < 3; ++k) {
        double const scaled = double(color[k]) * levels;
        if (color[k] <= 0 || color[k] >= 1)
            continue;
        double const within = scaled - std::floor(scaled);
        color[k] = float((draw.integer(0, int(levels) - 1) + within) / levels);
    }
    return color;
}

// A shading's numbers moved so that its colour changes beyond what the light's colour explains
// (red team 8 divided it out): L and V tilted by up to 2 degrees on their side of the surface (a viewer on the
// mirror direction stays on it, at the light stays at it), ka, kd, ks and a shininess other than
// 1 each times 0.8 to 1.25, the albedo's channels too.
void jitter_shading(Case& c, Draw& draw)
{
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    vec3 const mirror = 2 * glm::dot(c.N, c.L) * c.N - c.L;
    bool const on_mirror = glm::length(c.V - mirror) < 1e-5f, at_light = glm::length(c.V - c.L) < 1e-6f;
    c.L = tilted(c.L, c.N, 2, draw);
    c.V = on_mirror ? 2 * glm::dot(c.N, c.L) * c.N - c.L : at_light ? c.L : tilted(c.V, c.N, 2, draw);
    c.ka *= in(0.8, 1.25), c.kd *= in(0.8, 1.25), c.ks *= in(0.8, 1.25);
    if (c.shininess != 1)
        c.shininess *= in(0.8, 1.25);
    c.albedo *= vec3{in(0.8, 1.1), in(0.8, 1.1), in(0.8, 1.1)};
}

// Under a seed: a shading's numbers moved (jitter_shading), then N, L and V turned half a turn
// about an axis (exact: the same dot products, a light behind stays behind), the light's colour dimmed channel by channel (to 60 to 95 %), the
// colours' channels cycled; d_att or d_fog scaled by a drawn 1.5 to 3 and the distance's ratio to
// it moved (moved_ratio), the fog's colours each channel dimmed on its own; a toon colour moved
// band by band (moved_bands). The cases in a drawn order.
void move_case(UnitTest& test, Draw& draw)
{
    Turn const turn = half_turn(draw);
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    vec3 const dim{in(0.6, 0.95), in(0.6, 0.95), in(0.6, 0.95)};
    float const distance_scale = in(1.5, 3);
    auto const cycled = [](vec3 c) { return vec3(c.y, c.z, c.x); };
    for (Case& c : test.cases) {
        if (test.function == Function::phong)
            jitter_shading(c, draw);
        c.N = turn(c.N), c.L = turn(c.L), c.V = turn(c.V);
        c.light_color = cycled(c.light_color * dim);
        c.albedo = cycled(c.albedo);
        if (test.function == Function::toon) {
            c.color = moved_bands(c.color, c.levels, draw);
        } else if (test.function == Function::fog) {
            c.color *= vec3{in(0.6, 1), in(0.6, 1), in(0.6, 1)};
            c.fog_color *= vec3{in(0.6, 1), in(0.6, 1), in(0.6, 1)};
        }
        c.color = cycled(c.color);
        c.fog_color = cycled(c.fog_color);
        float const ratio = c.limit > 0 ? moved_ratio(c.distance / c.limit, draw) : 0;
        c.limit *= distance_scale;
        c.distance = ratio * c.limit;
        c.label = moved(c.label, test.function == Function::phong         ? "its numbers changed, " + turn.text + ", the light dimmed, the colours' channels cycled"
                                 : test.function == Function::attenuation ? "d_att scaled, the distance moved"
                                 : test.function == Function::fog         ? "d_fog scaled, the distance moved, the colours changed"
                                                                          : "the colour's channels moved to other bands and cycled");
    }
    rotate_cases(test.cases, draw);
}

}  // namespace

const std::vector<UnitTest>& unit_tests()
{
    return tests_for_seed<UnitTest>(
        "phong", make_unit_tests, move_case, "phong_all_terms", &UnitTest::cases, drawn_shadings);
}

const std::vector<RenderTest>& render_tests()
{
    return tests_for_seed<RenderTest>("phong", make_render_tests, move_scene);
}

std::vector<std::string> test_names() { return cases::test_names(unit_tests(), render_tests()); }

}  // namespace grader::cases::phong
