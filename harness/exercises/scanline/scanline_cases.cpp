#include "scanline_cases.hpp"

#include "cases/seed.hpp"
#include "cases/variation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

namespace grader::cases::scanline {

namespace {

using glm::ivec2;
using glm::vec2;
using glm::vec3;

vec3 const white{1, 1, 1};
vec3 const red{1, 0, 0}, green{0, 1, 0}, blue{0, 0, 1};

Triangle flat_colored(ivec2 p0, ivec2 p1, ivec2 p2, vec3 color, float depth = 0.5f)
{
    return {{p0, depth, color}, {p1, depth, color}, {p2, depth, color}};
}

Case table(std::string label, ivec2 p0, ivec2 p1, ivec2 p2) { return {std::move(label), {flat_colored(p0, p1, p2, white)}}; }

// Drawn for each student (cases/seed.hpp): triangles with their vertices anywhere on the canvas,
// none degenerate (twice the area at least 20 pixels).
std::vector<Case> drawn_tables()
{
    Draw draw("scanline.table_basic");
    auto const pixel = [&] { return ivec2{draw.integer(0, canvas_width - 1), draw.integer(0, canvas_height - 1)}; };
    std::vector<Case> cases;
    while (cases.size() < 2) {
        ivec2 const p0 = pixel(), p1 = pixel(), p2 = pixel();
        ivec2 const e1 = p1 - p0, e2 = p2 - p0;
        if (std::abs(e1.x * e2.y - e1.y * e2.x) >= 20)
            cases.push_back(table("drawn for you", p0, p1, p2));
    }
    return cases;
}

std::vector<Test> make_tests()
{
    ivec2 const a{1, 1}, b{13, 4}, c{5, 10};
    Triangle const rgb{{{1, 1}, 0.5f, red}, {{14, 3}, 0.5f, green}, {{6, 10}, 0.5f, blue}};
    // two triangles that cross in depth: each is in front over part of the other
    Triangle const near_left{{{0, 1}, 0.2f, red}, {{15, 2}, 0.8f, red}, {{3, 11}, 0.2f, red}};
    Triangle const near_right{{{1, 3}, 0.7f, blue}, {{15, 0}, 0.3f, blue}, {{12, 11}, 0.3f, blue}};
    Triangle const quad_low = flat_colored({2, 1}, {13, 2}, {3, 10}, green, 0.4f);
    Triangle const quad_high = flat_colored({13, 2}, {14, 10}, {3, 10}, blue, 0.4f);

    return {
        {"table_basic", Function::scanline_table,
         {table("a triangle", a, b, c), table("another triangle", {0, 0}, {7, 2}, {3, 5}),
          table("a wide triangle", {12, 3}, {2, 6}, {8, 11})}},
        {"table_any_vertex_order", Function::scanline_table,
         {table("order abc", a, b, c), table("order acb", a, c, b), table("order bac", b, a, c),
          table("order bca", b, c, a), table("order cab", c, a, b), table("order cba", c, b, a)}},
        {"table_flat_and_thin", Function::scanline_table,
         {table("flat top", {0, 5}, {10, 5}, {5, 0}), table("flat bottom", {0, 0}, {10, 0}, {5, 6}),
          table("a sliver", {0, 0}, {15, 3}, {15, 4}), table("a segment (collinear vertices)", {0, 0}, {6, 3}, {12, 6}),
          table("a single point", {3, 3}, {3, 3}, {3, 3})}},
        {"fill", Function::rasterize,
         {{"one white triangle", {flat_colored(a, b, c, white)}},
          {"a thin triangle", {flat_colored({0, 2}, {15, 5}, {2, 4}, white)}}}},
        {"color_interpolation", Function::rasterize, {{"red, green and blue vertices", {rgb}}}},
        {"depth_test", Function::rasterize, {{"two triangles crossing in depth", {near_left, near_right}}}},
        {"draw_order", Function::rasterize,
         {{"red drawn first", {near_left, near_right}}, {"blue drawn first", {near_right, near_left}}}},
        {"shared_edge", Function::rasterize, {{"a quad as two triangles", {quad_low, quad_high}}}},
        {"off_canvas", Function::rasterize,
         {{"partly off the left and top", {flat_colored({-6, -4}, {9, 3}, {2, 9}, white)}},
          {"partly off the right and bottom", {rgb, flat_colored({10, 6}, {25, 8}, {13, 20}, green, 0.3f)}},
          {"entirely outside", {flat_colored({-20, -20}, {-5, -18}, {-9, -3}, white)}},
          {"larger than the canvas", {flat_colored({-30, -30}, {60, -10}, {-10, 50}, white)}}}},
        {"degenerate", Function::rasterize,
         {{"a point and a segment drawn in front of a triangle",
           {flat_colored(a, b, c, green, 0.6f), flat_colored({6, 5}, {6, 5}, {6, 5}, red, 0.1f),
            flat_colored({2, 2}, {8, 5}, {14, 8}, red, 0.1f)}}}},
        {"speed", Function::rasterize, {}},  // on speed_triangles(): a timed test
    };
}

int twice_area(const Triangle& t)
{
    glm::ivec2 const e1 = t.v1.pixel - t.v0.pixel, e2 = t.v2.pixel - t.v0.pixel;
    return e1.x * e2.y - e1.y * e2.x;
}

// A test's vertices moved by a drawn pixel left or right, the same for each place they
// stand on (an edge two triangles share stays shared, the pairs of draw_order stay pairs; the rows
// stay: a flat top stays flat): other spans, which no mirror of a public triangle gives (red team
// 8 mirrored those). The vertices of a degenerate triangle stay; a draw that would flip a triangle
// or flatten it is drawn again (at most 20 times, then nothing moves).
void nudge(Test& test, Draw& draw)
{
    auto const place = [](const Vertex& v) { return std::pair(v.pixel.x, v.pixel.y); };
    std::set<std::pair<int, int>> fixed;
    for (Case const& c : test.cases)
        for (Triangle const& t : c.triangles)
            if (twice_area(t) == 0)
                for (Vertex const* v : {&t.v0, &t.v1, &t.v2})
                    fixed.insert(place(*v));
    for (int attempt = 0; attempt < 20; ++attempt) {
        std::map<std::pair<int, int>, int> shift;
        Test nudged = test;
        bool kept = true;
        for (Case& c : nudged.cases)
            for (Triangle& t : c.triangles) {
                int const area = twice_area(t);
                for (Vertex* v : {&t.v0, &t.v1, &t.v2}) {
                    auto const [it, is_new] = shift.try_emplace(place(*v), 0);
                    if (is_new && !fixed.count(place(*v)))
                        it->second = draw.integer(0, 1) == 1 ? 1 : -1;
                    v->pixel.x += it->second;
                }
                int const nudged_area = twice_area(t);
                kept = kept && (area == 0 ? nudged_area == 0 : nudged_area != 0 && (nudged_area > 0) == (area > 0));
            }
        if (kept) {
            test = std::move(nudged);
            return;
        }
    }
}

// Under a seed: the test's vertices nudged (above), then every case mirrored left to right on the
// canvas (x -> width - 1 - x: exact, what was off the left is off the right) or top to bottom,
// its colours' channels cycled; the pairs of draw_order stay pairs.
void move(Test& test, Draw& draw)
{
    bool const across = draw.integer(0, 1) == 1;
    bool const twice = draw.integer(0, 1) == 1;
    auto const colour = [&](vec3 c) { return twice ? vec3(c.z, c.x, c.y) : vec3(c.y, c.z, c.x); };
    nudge(test, draw);
    for (Case& c : test.cases) {
        for (Triangle& t : c.triangles)
            for (Vertex* v : {&t.v0, &t.v1, &t.v2}) {
                if (across)
                    v->pixel.x = canvas_width - 1 - v->pixel.x;
                else
                    v->pixel.y = canvas_height - 1 - v->pixel.y;
                v->color = colour(v->color);
            }
        c.label = moved(c.label, std::string(across ? "nudged, mirrored left to right" : "nudged, mirrored top to bottom") +
                                     ", the colours (r, g, b) drawn as " + (twice ? "(b, r, g)" : "(g, b, r)"));
    }
}

}  // namespace


namespace {

// Whether bresenham() has one answer from a to b: the contract lets a line break its ties either
// way (a pixel exactly 1/2 from the ideal line), and a student's own bresenham() draws scanline's
// speed test, so its edges have none. A tie needs an even step count along the major axis that
// is not the minor's (a diagonal has none, nor a horizontal or vertical line).
bool tie_free(glm::ivec2 a, glm::ivec2 b)
{
    int const dx = std::abs(b.x - a.x), dy = std::abs(b.y - a.y);
    int const major = std::max(dx, dy), minor = std::min(dx, dy);
    return minor == 0 || minor == major || major % 2 == 1;
}

// The triangle's vertices moved so that no edge has a tie: p1 a pixel along the first edge's
// major axis (its step count, even, becomes odd), then p2 to the nearest place, at most 3 pixels
// away, where neither of its edges has one; nowhere, or where the triangle comes out so thin that
// barycentric()'s degenerate_epsilon (any value the contract allows) could decide whether it is
// drawn, it becomes a point (which draws nothing).
void untie(glm::ivec2 (&pixel)[3])
{
    glm::ivec2 const d = pixel[1] - pixel[0];
    if (!tie_free(pixel[0], pixel[1])) {
        int const axis = std::abs(d.x) >= std::abs(d.y) ? 0 : 1;
        pixel[1][axis] += d[axis] >= 0 ? 1 : -1;
    }
    bool found = false;
    for (int r = 0; r <= 3 && !found; ++r)
        for (int ox = -r; ox <= r && !found; ++ox)
            for (int oy = -r; oy <= r && !found; ++oy) {
                glm::ivec2 const q = pixel[2] + glm::ivec2(ox, oy);
                if (std::max(std::abs(ox), std::abs(oy)) == r && tie_free(pixel[1], q) && tie_free(q, pixel[0])) {
                    pixel[2] = q;
                    found = true;
                }
            }
    glm::ivec2 const e1 = pixel[1] - pixel[0], e2 = pixel[2] - pixel[0], e3 = pixel[2] - pixel[1];
    double const cross = std::abs(double(e1.x) * e2.y - double(e1.y) * e2.x);
    double const longest = std::max({glm::dot(glm::dvec2(e1), glm::dvec2(e1)), glm::dot(glm::dvec2(e2), glm::dvec2(e2)),
                                     glm::dot(glm::dvec2(e3), glm::dvec2(e3))});
    if (!found || (cross > 0 && cross < 2e-3 * longest))
        pixel[1] = pixel[2] = pixel[0];
}

}  // namespace

std::vector<Triangle> speed_triangles(std::uint64_t seed, std::uint32_t count)
{
    cases::SplitMix64 random(seed);
    auto next = [&] { return random.next(); };
    auto unit = [&] { return float(next() >> 40) * (1.0f / float(1 << 24)); };  // in [0, 1)
    auto between = [&](float low, float high) { return low + (high - low) * unit(); };
    int const height = speed_rows_per_record * int(count), margin = 48;
    std::vector<std::uint32_t> layer(count);  // each triangle's depth layer, in an order of their own
    for (std::uint32_t k = 0; k < count; ++k)
        layer[k] = k;
    for (std::uint32_t k = count; k > 1; --k)
        std::swap(layer[k - 1], layer[next() % k]);
    // Every block the same mix, so that one is as much work as another and each program's fastest
    // block is its least disturbed, not its lightest: triangle k's "kind" is drawn in the k-th of
    // `count` equal slices of [0, 1) (so many of each kind, their sizes spread evenly over their
    // range), the slices dealt in an order of their own.
    std::vector<std::uint32_t> slice(count);
    for (std::uint32_t k = 0; k < count; ++k)
        slice[k] = k;
    for (std::uint32_t k = count; k > 1; --k)
        std::swap(slice[k - 1], slice[next() % k]);
    auto within = [](float low, float high, float at) { return low + (high - low) * at; };
    std::vector<Triangle> triangles;
    triangles.reserve(count);
    for (std::uint32_t k = 0; k < count; ++k) {
        vec2 const centre(between(-float(margin), float(speed_width + margin)), between(-float(margin), float(height + margin)));
        float const kind = (float(slice[k]) + unit()) / float(count);
        vec2 p[3];
        if (kind < 0.88f) {  // small, medium and large: three vertices around the centre
            float const radius = kind < 0.45f ? within(2, 12, kind / 0.45f)
                                 : kind < 0.78f ? within(12, 60, (kind - 0.45f) / 0.33f)
                                                : within(60, 200, (kind - 0.78f) / 0.10f);
            float const turn = between(0, 6.2831853f);
            for (int v = 0; v < 3; ++v) {
                float const angle = turn + 2.0943951f * float(v) + between(-0.6f, 0.6f);
                p[v] = centre + radius * between(0.5f, 1.0f) * vec2(std::cos(angle), std::sin(angle));
            }
        } else if (kind < 0.97f) {  // a sliver: long, a few pixels wide
            float const angle = between(0, 6.2831853f), length = within(60, 400, (kind - 0.88f) / 0.09f), width = between(2, 5);
            vec2 const along(std::cos(angle), std::sin(angle)), across(-along.y, along.x);
            p[0] = centre - 0.5f * length * along;
            p[1] = centre + 0.5f * length * along;
            p[2] = centre + between(-0.4f, 0.4f) * length * along + width * across;
        } else {  // degenerate: a point, or three pixels in a line
            glm::ivec2 const step(int(between(-20, 20)), int(between(-20, 20)));
            bool const point = unit() < 0.3f;
            for (int v = 0; v < 3; ++v)
                p[v] = centre + (point ? vec2(0) : vec2(step * v));
        }
        if (unit() < 0.5f)
            std::swap(p[1], p[2]);  // either winding
        glm::ivec2 pixel[3];
        for (int v = 0; v < 3; ++v)
            pixel[v] = glm::ivec2(glm::floor(p[v]));
        if (kind < 0.97f)
            untie(pixel);
        float const base = (float(layer[k]) + 0.3f) / float(count), spread = 0.4f / float(count);
        Vertex vertices[3];
        for (int v = 0; v < 3; ++v)
            vertices[v] = {pixel[v], base + spread * unit(), vec3(unit(), unit(), unit())};
        triangles.push_back({vertices[0], vertices[1], vertices[2]});
    }
    return triangles;
}

const std::vector<Test>& tests()
{
    return tests_for_seed<Test>("scanline", make_tests, move, "table_basic", &Test::cases, drawn_tables);
}

}  // namespace grader::cases::scanline
