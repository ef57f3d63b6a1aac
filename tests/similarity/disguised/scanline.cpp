// TP 3 - remplissage par balayage
#include "scanline.hpp"

#include "bresenham.hpp"

#include <algorithm>
#include <map>

namespace ex {

std::vector<Span> scanline_table(glm::ivec2 p0, glm::ivec2 p1, glm::ivec2 p2)
{
    std::map<int, Span> lignes;
    for (auto const& cote : {std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}})
        for (glm::ivec2 pt : bresenham(cote.first, cote.second)) {
            auto [pos, nouveau] = lignes.try_emplace(pt.y, Span{pt.y, pt.x, pt.x});
            pos->second.x_max = std::max(pos->second.x_max, pt.x);   // on elargit a droite
            pos->second.x_min = std::min(pos->second.x_min, pt.x);   // puis a gauche
        }
    std::vector<Span> resultat;
    for (auto const& [ligne, intervalle] : lignes)
        resultat.push_back(intervalle);
    return resultat;
}

void rasterize(Canvas& toile, const ScreenVertex& s0, const ScreenVertex& s1, const ScreenVertex& s2)
{
    auto const orient = [](glm::vec2 de, glm::vec2 vers, glm::vec2 q) {
        return (vers.x - de.x) * (q.y - de.y) - (vers.y - de.y) * (q.x - de.x);
    };
    glm::vec2 const A(s0.pixel), B(s1.pixel), C(s2.pixel);
    float const aire = orient(A, B, C);
    float const plus_long = std::max({glm::dot(B - A, B - A), glm::dot(C - B, C - B), glm::dot(A - C, A - C)});
    if (std::abs(aire) <= 1e-6f * plus_long)
        return;   /* triangle plat */
    for (Span const& sp : scanline_table(s0.pixel, s1.pixel, s2.pixel))
        for (int col = std::max(sp.x_min, 0); col <= std::min(sp.x_max, toile.width - 1); ++col) {
            if (sp.y < 0 || sp.y >= toile.height)
                break;
            glm::vec2 const q(col, sp.y);
            glm::vec3 const w = glm::vec3(orient(B, C, q), orient(C, A, q), orient(A, B, q)) / aire;
            std::size_t const idx = std::size_t(sp.y) * toile.width + col;
            float const z = w.x * s0.depth + w.y * s1.depth + w.z * s2.depth;
            if (z < toile.depth[idx]) {
                toile.color[idx] = w.x * s0.color + w.y * s1.color + w.z * s2.color;
                toile.depth[idx] = z;
            }
        }
}

}  // namespace ex
