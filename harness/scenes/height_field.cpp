#include "height_field.hpp"

#include <cmath>

namespace grader {

namespace {

float bump(float u, float center, float half_width)
{
    float const d = std::abs(u - center);
    if (d >= half_width)
        return 0;
    float const c = std::cos(1.5707963f * d / half_width);
    return c * c;
}

}  // namespace

float two_bumps(glm::vec2 uv)
{
    float const u = uv.x - std::floor(uv.x);
    return 0.05f + 0.9f * bump(u, 0.3f, 0.1f) + 0.75f * bump(u, 0.62f, 0.12f);
}

std::vector<float> height_texture(const HeightField& h, int width, int height)
{
    std::vector<float> values(std::size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            values[std::size_t(y) * width + x] = h({(x + 0.5f) / float(width), (y + 0.5f) / float(height)});
    return values;
}

glm::vec2 exact_visible_uv(const HeightField& h, glm::vec2 uv, glm::vec3 V, float height_scale)
{
    glm::dvec2 const offset = double(height_scale) * glm::dvec2(V.x, V.y) / double(V.z);
    auto const above = [&](double t) { return t - double(h(glm::vec2(glm::dvec2(uv) + t * offset))); };  // > 0: in the air
    int const samples = 20000;
    double previous = 1;
    if (above(1) <= 0)
        return glm::vec2(glm::dvec2(uv) + offset);
    for (int k = 1; k <= samples; ++k) {
        double const t = 1 - double(k) / samples;
        if (above(t) <= 0) {
            double high = previous, low = t;  // above(high) > 0 >= above(low)
            for (int i = 0; i < 50; ++i) {
                double const mid = 0.5 * (high + low);
                (above(mid) > 0 ? high : low) = mid;
            }
            return glm::vec2(glm::dvec2(uv) + 0.5 * (high + low) * offset);
        }
        previous = t;
    }
    return uv;  // h >= 0 everywhere: not reached
}

}  // namespace grader
