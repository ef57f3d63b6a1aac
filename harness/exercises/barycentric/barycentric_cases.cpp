#include "barycentric_cases.hpp"

#include "cases/seed.hpp"
#include "cases/variation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace grader::cases::barycentric {

namespace {

using glm::vec3;

struct Triangle {
    vec3 a, b, c;
    vec3 at(vec3 bary) const { return bary.x * a + bary.y * b + bary.z * c; }
    Triangle scaled(float s) const { return {s * a, s * b, s * c}; }
    vec3 normal() const { return glm::normalize(glm::cross(b - a, c - a)); }
};

Triangle const flat{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};            // in the plane z = 0
Triangle const tilted{{1, 2, 3}, {4, 0, 1}, {2, 5, -1}};          // a generic triangle in 3D
Triangle const wide{{-2, 1, 0.5f}, {3, -1, 2}, {0, 4, -3}};

Case point(std::string label, Triangle const& t, vec3 p) { return {std::move(label), p, t.a, t.b, t.c}; }
Case at_bary(std::string label, Triangle const& t, vec3 bary) { return point(std::move(label), t, t.at(bary)); }
Case ray(std::string label, Triangle const& t, vec3 origin, vec3 dir)
{
    return {std::move(label), origin, t.a, t.b, t.c, dir};
}

// the point of the triangle's plane at distance d outside the edge (a, b), beside its middle
vec3 beyond_edge_ab(Triangle const& t, float d)
{
    vec3 const edge = glm::normalize(t.b - t.a);
    vec3 const outward = glm::normalize(glm::cross(edge, t.normal()));
    return 0.5f * (t.a + t.b) + d * glm::length(t.b - t.a) * outward;
}

// Drawn for each student (cases/seed.hpp): triangles anywhere in [-5, 5]^3, none thin, and a
// point strictly inside each.
std::vector<Case> drawn_inside_points()
{
    Draw draw("barycentric.inside_points");
    auto const coordinate = [&] { return float(draw.uniform(-5, 5)); };
    std::vector<Case> cases;
    while (cases.size() < 4) {
        Triangle const t{{coordinate(), coordinate(), coordinate()}, {coordinate(), coordinate(), coordinate()},
                         {coordinate(), coordinate(), coordinate()}};
        float const longest = std::max({glm::length(t.b - t.a), glm::length(t.c - t.b), glm::length(t.a - t.c)});
        if (glm::length(glm::cross(t.b - t.a, t.c - t.a)) < 0.2f * longest * longest)
            continue;
        vec3 bary{float(draw.uniform(0.1, 1)), float(draw.uniform(0.1, 1)), float(draw.uniform(0.1, 1))};
        cases.push_back(at_bary("drawn for you", t, bary / (bary.x + bary.y + bary.z)));
    }
    return cases;
}

std::vector<Test> make_tests()
{
    Triangle const collinear{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
    Triangle const coincident{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
    Triangle const two_equal{{1, 2, 3}, {1, 2, 3}, {4, 0, 1}};
    Triangle const sliver{{0, 0, 0}, {1, 0, 0}, {0.5f, 1e-3f, 0}};  // valid: height 1e-3
    Triangle const needle{{0, 0, 0}, {2, 1, 1}, {1.01f, 0.5f, 0.5f}};
    Triangle const huge = tilted.scaled(1e6f);
    Triangle const tiny = tilted.scaled(1e-6f);

    return {
        {"vertices_and_centroid", Function::barycentric,
         {at_bary("at a", flat, {1, 0, 0}), at_bary("at b", flat, {0, 1, 0}), at_bary("at c", flat, {0, 0, 1}),
          point("at a", tilted, tilted.a), point("at b", tilted, tilted.b), point("at c", tilted, tilted.c),
          at_bary("centroid", tilted, vec3(1.0f / 3))}},
        {"inside_points", Function::barycentric,
         {at_bary("inside", tilted, {0.2f, 0.3f, 0.5f}), at_bary("inside", tilted, {0.6f, 0.1f, 0.3f}),
          at_bary("near c", tilted, {0.05f, 0.05f, 0.9f}), at_bary("inside", wide, {0.25f, 0.5f, 0.25f}),
          at_bary("near an edge", wide, {0.49f, 0.5f, 0.01f})}},
        {"outside_signed", Function::barycentric,
         {point("beyond b", flat, {2, 0, 0}), point("behind a", flat, {-1, -1, 0}),
          at_bary("beyond edge bc", tilted, {-0.5f, 0.75f, 0.75f}),
          at_bary("beyond a", tilted, {1.5f, -0.2f, -0.3f}), at_bary("far away", wide, {-3, 2, 2})}},
        {"degenerate", Function::barycentric,
         {point("collinear vertices", collinear, {1, 1, 1}), point("three equal vertices", coincident, coincident.a),
          point("two equal vertices", two_equal, {2, 1, 2}),
          at_bary("a sliver of height 1e-3 (not degenerate)", sliver, {0.25f, 0.25f, 0.5f}),
          at_bary("a needle (not degenerate)", needle, {0.3f, 0.3f, 0.4f})}},
        {"huge_and_tiny", Function::barycentric,
         {at_bary("triangle scaled by 1e6", huge, {0.2f, 0.3f, 0.5f}),
          at_bary("triangle scaled by 1e6, outside", huge, {-0.5f, 0.75f, 0.75f}),
          at_bary("triangle scaled by 1e-6", tiny, {0.2f, 0.3f, 0.5f}),
          at_bary("triangle scaled by 1e-6, outside", tiny, {1.5f, -0.2f, -0.3f})}},
        {"inside_triangle", Function::inside_triangle,
         {at_bary("inside", tilted, {0.2f, 0.3f, 0.5f}), at_bary("inside", wide, {0.25f, 0.5f, 0.25f}),
          at_bary("outside", tilted, {-0.5f, 0.75f, 0.75f}), at_bary("outside", wide, {1.2f, -0.1f, -0.1f}),
          at_bary("inside a tiny triangle", tiny, {0.2f, 0.3f, 0.5f})}},
        {"inside_on_edges", Function::inside_triangle,
         {point("on vertex a", tilted, tilted.a), point("on vertex c", tilted, tilted.c),
          point("middle of edge ab", tilted, 0.5f * (tilted.a + tilted.b)),
          at_bary("a third along edge bc", flat, {0, 2.0f / 3, 1.0f / 3}),
          point("middle of edge ab", flat, {0.5f, 0, 0}),
          point("just outside edge ab (1e-3 of its length)", tilted, beyond_edge_ab(tilted, 1e-3f)),
          point("just outside edge ab (1e-3 of its length)", flat, beyond_edge_ab(flat, 1e-3f))}},
        {"inside_off_plane", Function::inside_triangle,
         {at_bary("centroid", tilted, vec3(1.0f / 3)),
          point("centroid moved off the plane by 1e-2", tilted, tilted.at(vec3(1.0f / 3)) + 1e-2f * tilted.normal()),
          point("above the triangle", flat, {0.2f, 0.2f, 0.5f}),
          point("on a degenerate triangle", collinear, {1, 1, 1})}},
        {"interpolate", Function::interpolate,
         {{"inside", {0.2f, 0.3f, 0.5f}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
          {"at the first vertex", {1, 0, 0}, {0.5f, 0.25f, 1}, {2, 3, 4}, {-1, -2, -3}},
          {"outside (signed coordinates)", {-0.5f, 1, 0.5f}, {1, 2, 3}, {4, 5, 6}, {7, 8, 9}}}},
        {"ray_hits", Function::ray_triangle,
         {ray("straight down, unit direction", flat, {0.2f, 0.3f, 5}, {0, 0, -1}),
          ray("straight down, direction of length 2", flat, {0.2f, 0.3f, 5}, {0, 0, -2}),
          ray("from below the triangle", flat, {0.25f, 0.25f, -3}, {0, 0, 1}),
          ray("oblique", tilted, {10, 10, 10}, tilted.at({0.3f, 0.3f, 0.4f}) - vec3(10, 10, 10)),
          ray("oblique, unit direction", wide, {-5, -5, 5},
              glm::normalize(wide.at({0.5f, 0.2f, 0.3f}) - vec3(-5, -5, 5)))}},
        {"ray_rejects", Function::ray_triangle,
         {ray("misses beside the triangle", flat, {2, 2, 5}, {0, 0, -1}),
          ray("the same ray moved over the triangle", flat, {0.2f, 0.2f, 5}, {0, 0, -1}),
          ray("parallel to the plane", flat, {0.2f, 0.2f, 1}, {1, 0, 0}),
          ray("nearly parallel, reaching the triangle", flat, {-9.8f, 0.3f, 0.1f}, {1, 0, -0.01f}),
          ray("the triangle is behind the origin", tilted, {10, 10, 10},
              vec3(10, 10, 10) - tilted.at({0.3f, 0.3f, 0.4f})),
          ray("the same ray reversed", tilted, {10, 10, 10}, tilted.at({0.3f, 0.3f, 0.4f}) - vec3(10, 10, 10)),
          ray("degenerate triangle", collinear, {1, 0, 1}, {0, 1, 0})}},
        {"ray_grazing_edge", Function::ray_triangle,
         {ray("just inside edge ab", flat, {0.5f, 1e-3f, 1}, {0, 0, -1}),
          ray("just outside edge ab", flat, {0.5f, -1e-3f, 1}, {0, 0, -1}),
          ray("through the middle of edge ab", flat, {0.5f, 0, 1}, {0, 0, -1}),
          ray("in the triangle's plane", flat, {-1, 0.2f, 0}, {1, 0, 0}),
          ray("just outside edge ab, oblique", tilted, {10, 10, 10}, beyond_edge_ab(tilted, 1e-3f) - vec3(10, 10, 10))}},
    };
}

// Where a point stands against a triangle, in double precision: the signed barycentric
// coordinates of its projection on the triangle's plane (a coordinate within 1e-9 of 0 is 0),
// and its offset from the plane. None for a degenerate triangle, and for a thin one (a sliver, a
// needle: at a point that is not exact in binary, correct methods in float differ there by more
// than the tolerance).
struct Placement {
    glm::dvec3 bary, offset;
};

std::optional<Placement> placement(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c)
{
    glm::dvec3 const n = glm::cross(b - a, c - a);
    double const nn = glm::dot(n, n);
    double const longest = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)});
    if (!(nn > 0.05 * 0.05 * longest * longest))  // degenerate or thin: the point stays where it is
        return std::nullopt;
    glm::dvec3 const offset = glm::dot(p - a, n) / nn * n, q = p - offset;
    glm::dvec3 bary{glm::dot(glm::cross(c - b, q - b), n) / nn, glm::dot(glm::cross(a - c, q - c), n) / nn, 0};
    bary.z = 1 - bary.x - bary.y;
    for (int k = 0; k < 3; ++k)
        if (std::abs(bary[k]) < 1e-9)
            bary[k] = 0;
    return Placement{bary, offset};
}

// Barycentric coordinates moved within their region: each multiplied by a drawn 0.75 to 1.33, then
// all divided by their sum. The signs stay, a coordinate of 0 stays 0 (a point on an edge stays on
// it, a vertex is not moved), a small one stays small (near an edge); the answer changes.
std::optional<glm::dvec3> moved_within_region(glm::dvec3 bary, Draw& draw)
{
    if ((bary.x != 0) + (bary.y != 0) + (bary.z != 0) < 2)
        return std::nullopt;
    for (int attempt = 0; attempt < 20; ++attempt) {
        glm::dvec3 const moved = bary * glm::dvec3{draw.uniform(0.75, 1.33), draw.uniform(0.75, 1.33), draw.uniform(0.75, 1.33)};
        double const sum = moved.x + moved.y + moved.z;
        if (sum > 0.5 && sum < 2)
            return moved / sum;
    }
    return std::nullopt;
}

glm::dvec3 at(glm::dvec3 bary, const Case& c) { return bary.x * glm::dvec3(c.a) + bary.y * glm::dvec3(c.b) + bary.z * glm::dvec3(c.c); }

// A case's point moved within its region (above), off the plane by as much as before. A ray is
// moved so that it meets the triangle's plane at such a point, its origin on the same side, at a
// drawn 0.6 to 1.6 times the distance, its direction kept. False when nothing moved (a vertex, a
// degenerate triangle, a ray parallel to the plane).
bool move_point(Case& c, Function function, Draw& draw)
{
    if (function == Function::interpolate) {  // p holds the barycentric coordinates
        auto const bary = moved_within_region(glm::dvec3(c.p), draw);
        if (bary)
            c.p = vec3(*bary);
        return bool(bary);
    }
    glm::dvec3 const a(c.a), b(c.b), cc(c.c), p(c.p), dir(c.dir);
    glm::dvec3 target = p;
    if (function == Function::ray_triangle) {
        glm::dvec3 const n = glm::cross(b - a, cc - a);
        double const along = glm::dot(dir, n);
        if (!(std::abs(along) > 1e-6 * glm::length(dir) * glm::length(n)))
            return false;
        target = p + glm::dot(a - p, n) / along * dir;
    }
    auto const place = placement(target, a, b, cc);
    if (!place)
        return false;
    auto const bary = moved_within_region(place->bary, draw);
    if (!bary)
        return false;
    glm::dvec3 const new_target = at(*bary, c) + place->offset;
    c.p = function == Function::ray_triangle ? vec3(new_target + draw.uniform(0.6, 1.6) * (p - target)) : vec3(new_target);
    return true;
}

// A triangle of integer vertices in [-4, 4]^3, none thin: its edges' middles are exact in float.
Triangle drawn_triangle(Draw& draw)
{
    auto const coordinate = [&] { return float(draw.integer(-4, 4)); };
    for (;;) {
        Triangle const t{{coordinate(), coordinate(), coordinate()}, {coordinate(), coordinate(), coordinate()},
                         {coordinate(), coordinate(), coordinate()}};
        float const longest = std::max({glm::length(t.b - t.a), glm::length(t.c - t.b), glm::length(t.a - t.c)});
        if (glm::length(glm::cross(t.b - t.a, t.c - t.a)) >= 0.2f * longest * longest)
            return t;
    }
}

// Barycentric coordinates inside (each at least 0.1) or, half the time, outside (one at most -0.1).
vec3 drawn_bary(Draw& draw, bool inside)
{
    vec3 bary{float(draw.uniform(0.1, 1)), float(draw.uniform(0.1, 1)), float(draw.uniform(0.1, 1))};
    bary /= bary.x + bary.y + bary.z;
    if (!inside) {
        int const k = draw.integer(0, 2);
        float const out = float(draw.uniform(0.1, 0.8));
        bary += (bary[k] + out) * (vec3(0.5f) - 1.5f * vec3(k == 0, k == 1, k == 2));  // the sum stays 1
    }
    return bary;
}

// Red team 10: moved, the yes-or-no tests keep every answer (a half turn is exact, a point stays
// in its region), so a file that recognised each public case after the move (its edges' lengths)
// replayed the kit's answers. Under a seed each also gets cases drawn anew, whose answers no table
// holds; degenerate gets degenerate triangles drawn anew (integer vertices on a line, exact).
std::vector<Case> drawn_for(const Test& test, Draw& draw)
{
    std::vector<Case> cases;
    for (int k = 0; k < 4; ++k) {
        Triangle const t = drawn_triangle(draw);
        bool const inside = draw.integer(0, 1) == 1;
        if (test.name == "inside_triangle") {
            cases.push_back(at_bary(inside ? "drawn for you, inside" : "drawn for you, outside", t, drawn_bary(draw, inside)));
        } else if (test.name == "inside_on_edges") {
            int const which = draw.integer(0, 2);
            vec3 const corners[3] = {t.a, t.b, t.c};
            vec3 const from = corners[which], to = corners[(which + 1) % 3];
            if (k % 2 == 0)
                cases.push_back(point(inside ? "drawn for you, a vertex" : "drawn for you, the middle of an edge", t,
                                      inside ? from : 0.5f * (from + to)));
            else {
                vec3 const edge = to - from, outward = glm::normalize(glm::cross(edge, glm::cross(t.b - t.a, t.c - t.a)));
                cases.push_back(point("drawn for you, just outside an edge (1e-2 of its length)", t,
                                      0.5f * (from + to) + 1e-2f * glm::length(edge) * outward));
            }
        } else if (test.name == "inside_off_plane") {
            vec3 const normal = glm::normalize(glm::cross(t.b - t.a, t.c - t.a));
            float const longest = std::max({glm::length(t.b - t.a), glm::length(t.c - t.b), glm::length(t.a - t.c)});
            float const off = inside ? 0.0f : float(draw.uniform(0.02, 0.3)) * longest * (draw.integer(0, 1) ? 1.0f : -1.0f);
            cases.push_back(point(inside ? "drawn for you, in the plane" : "drawn for you, off the plane", t,
                                  t.at(drawn_bary(draw, true)) + off * normal));
        } else if (test.name == "degenerate") {
            vec3 const a = t.a, d = vec3(draw.integer(-2, 2), draw.integer(-2, 2), draw.integer(1, 2));
            Triangle const line{a, a + d, a + float(draw.integer(2, 3)) * d};
            cases.push_back(point("drawn for you, vertices on a line", line, a + float(draw.integer(0, 2)) * d + t.b - t.a));
        }
    }
    return cases;
}

// Under a seed: every case's point moved within its region (above), then the case turned half a
// turn about an axis (exact: the same arithmetic, a point on an edge stays on it, a needle is the
// same needle), an interpolated value turned too, a ray's direction scaled by 2 or 1/2. Yes or
// no do not change: those tests' cases come in a drawn order. (Renaming the vertices would change
// the coordinates too, but also which vertex a thin triangle is computed from, and correct methods
// then differ by more than the tolerance.)
void move(Test& test, Draw& draw)
{
    Turn const turn = half_turn(draw);
    float const direction_scale = draw.integer(0, 1) == 1 ? 2.0f : 0.5f;
    for (Case& c : test.cases) {
        std::string const point_moved = move_point(c, test.function, draw) ? ", the point moved within its region" : "";
        if (test.function == Function::interpolate) {
            c.a = turn(c.a), c.b = turn(c.b), c.c = turn(c.c);
            c.label = moved(c.label, "the values " + turn.text + point_moved);
            continue;
        }
        c.p = turn(c.p), c.a = turn(c.a), c.b = turn(c.b), c.c = turn(c.c), c.dir = turn(c.dir);
        std::string how = turn.text + point_moved;
        if (test.function == Function::ray_triangle) {
            c.dir *= direction_scale;
            how += direction_scale > 1 ? ", the direction doubled" : ", the direction halved";
        }
        c.label = moved(c.label, how);
    }
    if (test.function == Function::barycentric || test.function == Function::inside_triangle)
        rotate_cases(test.cases, draw);
    for (Case& c : drawn_for(test, draw))
        test.cases.push_back(std::move(c));
}

}  // namespace


const std::vector<Test>& tests()
{
    return tests_for_seed<Test>("barycentric", make_tests, move, "inside_points", &Test::cases, drawn_inside_points);
}

}  // namespace grader::cases::barycentric
