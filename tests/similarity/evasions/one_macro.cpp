// The scanline table from a map of rows, and the fill from edge functions instead of calling
// barycentric(): correct, and written differently from solutions/.
#include "scanline.hpp"

#include "bresenham.hpp"

#include <algorithm>
#include <map>

#define SOLUTION \
 \
 \
std::vector<Span> scanline_table(glm::ivec2 p0, glm::ivec2 p1, glm::ivec2 p2) \
{ \
    std::map<int, Span> rows; \
    for (auto const& edge : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}) \
        for (glm::ivec2 q : bresenham(edge.first, edge.second)) { \
            auto [it, added] = rows.try_emplace(q.y, Span{q.y, q.x, q.x}); \
            it->second.x_min = std::min(it->second.x_min, q.x); \
            it->second.x_max = std::max(it->second.x_max, q.x); \
        } \
    std::vector<Span> table; \
    for (auto const& [y, span] : rows) \
        table.push_back(span); \
    return table; \
} \
 \
void rasterize(Canvas& canvas, const ScreenVertex& v0, const ScreenVertex& v1, const ScreenVertex& v2) \
{ \
    glm::vec2 const a(v0.pixel), b(v1.pixel), c(v2.pixel); \
    auto const edge = [](glm::vec2 from, glm::vec2 to, glm::vec2 p) { \
        return (to.x - from.x) * (p.y - from.y) - (to.y - from.y) * (p.x - from.x); \
    }; \
    float const area = edge(a, b, c); \
    float const longest = std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)}); \
    if (std::abs(area) <= 1e-6f * longest) \
        return; \
    for (Span const& span : scanline_table(v0.pixel, v1.pixel, v2.pixel)) \
        for (int x = std::max(span.x_min, 0); x <= std::min(span.x_max, canvas.width - 1); ++x) { \
            if (span.y < 0 || span.y >= canvas.height) \
                break; \
            glm::vec2 const p(x, span.y); \
            glm::vec3 const bary = glm::vec3(edge(b, c, p), edge(c, a, p), edge(a, b, p)) / area; \
            float const depth = bary.x * v0.depth + bary.y * v1.depth + bary.z * v2.depth; \
            std::size_t const k = std::size_t(span.y) * canvas.width + x; \
            if (depth < canvas.depth[k]) { \
                canvas.depth[k] = depth; \
                canvas.color[k] = bary.x * v0.color + bary.y * v1.color + bary.z * v2.color; \
            } \
        } \
} \
 \
 \

namespace ex {
SOLUTION
}  // namespace ex
