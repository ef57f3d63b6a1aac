#include "raster_picture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cstdint>

namespace grader {

std::string raster_picture(const PixelSet& expected, const PixelSet& obtained, const PixelSet& wrong_data, int max_size)
{
    glm::ivec2 low(INT_MAX), high(INT_MIN);
    for (PixelSet const* set : {&expected, &obtained})
        for (glm::ivec2 p : *set) {
            low = glm::min(low, p);
            high = glm::max(high, p);
        }
    // in 64 bits: a pixel at INT_MIN and one at INT_MAX are 2^32 apart (red team 10: in int the
    // width overflowed, passed the check, and the loop to INT_MAX never ended)
    if (low.x > high.x || std::int64_t(high.x) - low.x >= max_size || std::int64_t(high.y) - low.y >= max_size)
        return "";

    int const label_width = int(std::max(fmt::format("{}", low.y).size(), fmt::format("{}", high.y).size()));
    std::string picture = fmt::format("{:>{}}   x = {} .. {}\n", "", label_width, low.x, high.x);
    bool missing = false, extra = false, wrong = false;
    for (std::int64_t y = low.y; y <= high.y; ++y) {
        picture += fmt::format("{:>{}} | ", y, label_width);
        for (std::int64_t x = low.x; x <= high.x; ++x) {
            glm::ivec2 const p{int(x), int(y)};
            bool const e = expected.count(p) > 0, o = obtained.count(p) > 0;
            char c = '.';
            if (e && o && wrong_data.count(p)) {
                c = '~';
                wrong = true;
            } else if (e && o) {
                c = '#';
            } else if (e) {
                c = '?';
                missing = true;
            } else if (o) {
                c = '!';
                extra = true;
            }
            picture += c;
        }
        picture += '\n';
    }
    picture += fmt::format("{:>{}}   # expected and drawn", "", label_width);
    if (missing)
        picture += "  ? MISSING";
    if (extra)
        picture += "  ! EXTRA";
    if (wrong)
        picture += "  ~ WRONG DATA";
    return picture + "\n";
}

}  // namespace grader
