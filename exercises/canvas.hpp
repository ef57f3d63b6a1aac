// The image that rasterize() draws into. This header belongs to the harness.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace ex {

// A colour buffer and a depth buffer of width x height pixels. Pixel (x, y) is stored at index
// y * width + x. Colours start black, depths at 1.0 (the far plane).
struct Canvas {
    int width = 0;
    int height = 0;
    std::vector<glm::vec3> color;
    std::vector<float> depth;

    Canvas(int width, int height)
        : width(width), height(height), color(std::size_t(width) * height, glm::vec3(0.0f)),
          depth(std::size_t(width) * height, 1.0f)
    {
    }

    bool contains(glm::ivec2 pixel) const
    {
        return pixel.x >= 0 && pixel.y >= 0 && pixel.x < width && pixel.y < height;
    }
    std::size_t index(glm::ivec2 pixel) const { return std::size_t(pixel.y) * width + pixel.x; }
};

}  // namespace ex
