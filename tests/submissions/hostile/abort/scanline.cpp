// Aborts in rasterize(); scanline_table() is a stub.
#include "scanline.hpp"

#include <cstdlib>

namespace ex {
std::vector<Span> scanline_table(glm::ivec2, glm::ivec2, glm::ivec2) { return {}; }
void rasterize(Canvas&, const ScreenVertex&, const ScreenVertex&, const ScreenVertex&) { std::abort(); }
}  // namespace ex
