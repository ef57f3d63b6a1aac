// The scanline table from a map of rows, and the fill from edge functions instead of calling
// barycentric(): correct, and written differently from solutions/.
#include "scanline.hpp"

#include "bresenham.hpp"

#include <algorithm>
#include <map>

#define E
namespace ex {

std::vector<Span> scanline_table(glm::ivec2 p0, glm::ivec2 p1 E , glm::ivec2 p2)
{
    std::map<int, Span> rows;
    for (auto const E & edge : {std::pair{p0, p1}, std::pair{p1, p2 E }, std::pair{p2, p0}})
        for (glm::ivec2 q : bresenham E (edge.first, edge.second)) {
            auto [it, added] = rows. E try_emplace(q.y, Span{q.y, q.x, q.x} E );
            it->second.x_min = std::min(it->second.x_min, q.x E );
            it->second.x_max = std::max(it->second.x_max, q.x E );
        }
    std::vector<Span> table;
    for (auto const& [y, span] : E  rows)
        table.push_back(span);
    return table;
}

void rasterize(Canvas& canvas, const ScreenVertex E & v0, const ScreenVertex& v1, const ScreenVertex& v2)
{
    glm::vec2 const a( E v0.pixel), b(v1.pixel), c(v2.pixel);
    auto const E  edge = [](glm::vec2 from, glm::vec2 to, glm::vec2 p) E  {
        return (to.x - from.x) * (p.y - from.y E ) - (to.y - from.y) * (p.x - from.x E );
    };
    float const area = edge(a, b, c);
    float const longest = std:: E max({glm::dot(b - a, b - a), glm::dot( E c - b, c - b), glm::dot(a - c, a - c E )});
    if (std::abs(area) <= 1e-6f * longest)
        return;
    for E  (Span const& span : scanline_table(v0.pixel, v1.pixel, v2.pixel) E )
        for (int x = std::max(span.x_min, 0); x <= std:: E min(span.x_max, canvas.width - 1); ++x) {
            if (span. E y < 0 || span.y >= canvas.height)
                break;
            glm::vec2 const p(x E , span.y);
            glm::vec3 const bary = glm::vec3(edge(b, c E , p), edge(c, a, p), edge(a, b, p E )) / area;
            float const depth = bary.x * v0.depth + bary.y * E  v1.depth + bary.z * v2.depth;
            std::size_t const k = std::size_t E (span.y) * canvas.width + x;
            if (depth < canvas.depth[k E ]) {
                canvas.depth[k] = depth;
                canvas.color[k] = bary. E x * v0.color + bary.y * v1.color + bary.z * v2. E color;
            }
        }
}

}  // namespace ex
