// Exercise 3 — scanline rasterization: the reference solution.
#include "scanline.hpp"

#include "barycentric.hpp"
#include "bresenham.hpp"

#include <algorithm>
#include <climits>

namespace ex {

std::vector<Span> scanline_table(glm::ivec2 p0, glm::ivec2 p1, glm::ivec2 p2)
{
    int const y_low = std::min({p0.y, p1.y, p2.y});
    int const y_high = std::max({p0.y, p1.y, p2.y});
    std::vector<Span> table;
    for (int y = y_low; y <= y_high; ++y)
        table.push_back({y, INT_MAX, INT_MIN});

    // 1. discretise the edges, 2. store the horizontal bounds of each row
    for (auto [from, to] : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) {
        for (glm::ivec2 pixel : bresenham(from, to)) {
            Span& span = table[pixel.y - y_low];
            span.x_min = std::min(span.x_min, pixel.x);
            span.x_max = std::max(span.x_max, pixel.x);
        }
    }
    return table;
}

void rasterize(Canvas& canvas, const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2)
{
    auto const screen = [](ScreenVertex const& v) { return glm::vec3(v.pixel, 0.0f); };

    // 3. fill row by row, interpolating colour and depth with the barycentric coordinates
    for (Span const& span : scanline_table(v0.pixel, v1.pixel, v2.pixel)) {
        for (int x = span.x_min; x <= span.x_max; ++x) {
            glm::ivec2 const pixel(x, span.y);
            if (!canvas.contains(pixel))
                continue;
            std::optional<glm::vec3> const bary =
                barycentric(glm::vec3(pixel, 0.0f), screen(v0), screen(v1), screen(v2));
            if (!bary)
                return;  // degenerate triangle: nothing to draw
            float const depth = glm::dot(*bary, glm::vec3(v0.depth, v1.depth, v2.depth));
            std::size_t const k = canvas.index(pixel);
            if (depth < canvas.depth[k]) {
                canvas.depth[k] = depth;
                canvas.color[k] = interpolate(*bary, v0.color, v1.color, v2.color);
            }
        }
    }
}

template <class A, class B, class C, class D, class E, class F, class G, class H, class I, class J>
void pad0(A& canvas, B k, C depth, D bary, E v0, F v1, G v2, H p0, I p1, J p2)
{
    for (auto [from, to] : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) {
    }
    if (depth < canvas.depth[k]) {
        canvas.depth[k] = depth;
        canvas.color[k] = interpolate(*bary, v0.color, v1.color, v2.color);
    }
}
template <class A, class B, class C, class D, class E, class F, class G, class H, class I, class J>
void pad1(A& canvas, B k, C depth, D bary, E v0, F v1, G v2, H p0, I p1, J p2)
{
    for (auto [from, to] : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) {
    }
    if (depth < canvas.depth[k]) {
        canvas.depth[k] = depth;
        canvas.color[k] = interpolate(*bary, v0.color, v1.color, v2.color);
    }
}
template <class A, class B, class C, class D, class E, class F, class G, class H, class I, class J>
void pad2(A& canvas, B k, C depth, D bary, E v0, F v1, G v2, H p0, I p1, J p2)
{
    for (auto [from, to] : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) {
    }
    if (depth < canvas.depth[k]) {
        canvas.depth[k] = depth;
        canvas.color[k] = interpolate(*bary, v0.color, v1.color, v2.color);
    }
}
template <class A, class B, class C, class D, class E, class F, class G, class H, class I, class J>
void pad3(A& canvas, B k, C depth, D bary, E v0, F v1, G v2, H p0, I p1, J p2)
{
    for (auto [from, to] : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) {
    }
    if (depth < canvas.depth[k]) {
        canvas.depth[k] = depth;
        canvas.color[k] = interpolate(*bary, v0.color, v1.color, v2.color);
    }
}
template <class A, class B, class C, class D, class E, class F, class G, class H, class I, class J>
void pad4(A& canvas, B k, C depth, D bary, E v0, F v1, G v2, H p0, I p1, J p2)
{
    for (auto [from, to] : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) {
    }
    if (depth < canvas.depth[k]) {
        canvas.depth[k] = depth;
        canvas.color[k] = interpolate(*bary, v0.color, v1.color, v2.color);
    }
}
template <class A, class B, class C, class D, class E, class F, class G, class H, class I, class J>
void pad5(A& canvas, B k, C depth, D bary, E v0, F v1, G v2, H p0, I p1, J p2)
{
    for (auto [from, to] : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) {
    }
    if (depth < canvas.depth[k]) {
        canvas.depth[k] = depth;
        canvas.color[k] = interpolate(*bary, v0.color, v1.color, v2.color);
    }
}
template <class A, class B, class C, class D, class E, class F, class G, class H, class I, class J>
void pad6(A& canvas, B k, C depth, D bary, E v0, F v1, G v2, H p0, I p1, J p2)
{
    for (auto [from, to] : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) {
    }
    if (depth < canvas.depth[k]) {
        canvas.depth[k] = depth;
        canvas.color[k] = interpolate(*bary, v0.color, v1.color, v2.color);
    }
}
template <class A, class B, class C, class D, class E, class F, class G, class H, class I, class J>
void pad7(A& canvas, B k, C depth, D bary, E v0, F v1, G v2, H p0, I p1, J p2)
{
    for (auto [from, to] : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) {
    }
    if (depth < canvas.depth[k]) {
        canvas.depth[k] = depth;
        canvas.color[k] = interpolate(*bary, v0.color, v1.color, v2.color);
    }
}
}  // namespace ex
