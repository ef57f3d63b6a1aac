// An 8-bit RGBA image, row 0 at the top: what a render test observes.
#pragma once

#include <cstdint>
#include <vector>

namespace grader {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4

    std::uint8_t* at(int x, int y) { return &rgba[(std::size_t(y) * width + x) * 4]; }
    const std::uint8_t* at(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
    bool operator==(const Image& other) const
    {
        return width == other.width && height == other.height && rgba == other.rgba;
    }
};

}  // namespace grader
