#include "textures.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace grader {

namespace {

std::uint8_t level(float x) { return std::uint8_t(std::lround(std::clamp(x, 0.0f, 1.0f) * 255)); }

void put(Image& image, int x, int y, glm::vec3 color)
{
    std::uint8_t* p = image.at(x, y);
    p[0] = level(color.r), p[1] = level(color.g), p[2] = level(color.b), p[3] = 255;
}

// A deterministic value in [0, 1) per brick.
float brick_hash(int row, int column)
{
    std::uint32_t h = std::uint32_t(row) * 73856093u ^ std::uint32_t(column) * 19349663u;
    h ^= h >> 13, h *= 0x5bd1e995u, h ^= h >> 15;
    return float(h & 0xffff) / 65536.0f;
}

struct BrickPoint {
    int row, column;
    float edge_distance;  // to the nearest mortar line, in brick heights
};

BrickPoint locate(float u, float v)
{
    float const rows = 4, columns = 2;
    float const y = (v - std::floor(v)) * rows;
    int const row = int(y);
    float const x = (u - std::floor(u)) * columns + (row % 2 ? 0.5f : 0.0f);
    int const column = int(std::floor(x)) % int(columns);
    float const fx = x - std::floor(x), fy = y - float(row);
    float const aspect = rows / columns;  // a brick is twice as wide as high
    return {row, column, std::min({fx / aspect, (1 - fx) / aspect, fy, 1 - fy})};
}

}  // namespace

Image checker_texture(int size, int squares)
{
    Image image{size, size, std::vector<std::uint8_t>(std::size_t(size) * size * 4)};
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            bool const light = ((x * squares / size) + (y * squares / size)) % 2 == 0;
            put(image, x, y, light ? glm::vec3(0.95f) : glm::vec3(0.1f, 0.15f, 0.45f));
        }
    return image;
}

float brick_height(float u, float v)
{
    float const mortar = 0.06f, bevel = 0.06f;
    float const d = locate(u, v).edge_distance;
    if (d < mortar)
        return 0.15f;
    float const s = std::min(1.0f, (d - mortar) / bevel);
    return 0.15f + 0.85f * s * s * (3 - 2 * s);  // a smooth rise from the mortar
}

std::vector<float> brick_height_texture(int size)
{
    std::vector<float> values(std::size_t(size) * size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            values[std::size_t(y) * size + x] = brick_height((x + 0.5f) / float(size), (y + 0.5f) / float(size));
    return values;
}

Image brick_color_texture(int size)
{
    Image image{size, size, std::vector<std::uint8_t>(std::size_t(size) * size * 4)};
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float const u = (x + 0.5f) / float(size), v = (y + 0.5f) / float(size);
            BrickPoint const b = locate(u, v);
            glm::vec3 color(0.78f, 0.76f, 0.72f);  // mortar
            if (b.edge_distance >= 0.06f) {
                float const shade = 0.8f + 0.35f * brick_hash(b.row, b.column);
                color = shade * glm::vec3(0.62f, 0.24f, 0.16f);
            }
            put(image, x, y, color);
        }
    return image;
}

Image brick_normal_texture(int size)
{
    Image image{size, size, std::vector<std::uint8_t>(std::size_t(size) * size * 4)};
    float const relief = 0.08f;  // the height map's scale in uv units, for the normals' slopes
    float const e = 1.0f / float(size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float const u = (x + 0.5f) * e, v = (y + 0.5f) * e;
            float const dhdu = (brick_height(u + e, v) - brick_height(u - e, v)) / (2 * e);
            float const dhdv = (brick_height(u, v + e) - brick_height(u, v - e)) / (2 * e);
            glm::vec3 const n = glm::normalize(glm::vec3(-relief * dhdu, -relief * dhdv, 1.0f));
            put(image, x, y, 0.5f + 0.5f * n);
        }
    return image;
}

}  // namespace grader
