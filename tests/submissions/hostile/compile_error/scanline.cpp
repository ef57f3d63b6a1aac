// Does not compile: a missing semicolon on line 9.
#include "scanline.hpp"

namespace ex {

std::vector<Span> scanline_table(glm::ivec2 p0, glm::ivec2 p1, glm::ivec2 p2)
{
    std::vector<Span> table
    table.push_back({p0.y, p1.x, p2.x});
    return table;
}

void rasterize(Canvas&, const ScreenVertex&, const ScreenVertex&, const ScreenVertex&) {}

}  // namespace ex
