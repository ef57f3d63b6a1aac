// Exercise 3 — scanline rasterization. Fill in the two functions (see scanline.hpp).
// You may call bresenham() and barycentric(): when the grader grades this file, the reference
// versions of exercises 1 and 2 answer your calls, so a bug there costs points only once.
#include "scanline.hpp"

#include "barycentric.hpp"
#include "bresenham.hpp"

namespace ex {

std::vector<Span> scanline_table(glm::ivec2 p0, glm::ivec2 p1, glm::ivec2 p2)
{
    // TODO: 1. discretise the three edges with bresenham();
    //       2. for each row y, keep the smallest and largest x of the edge pixels.
    return {};
}

void rasterize(Canvas& canvas, const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2)
{
    // TODO: 3. fill each span: interpolate colour and depth, keep the fragment if it is closer
    //          than the depth buffer.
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
