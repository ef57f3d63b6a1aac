#include "height_field.hpp"

#include <algorithm>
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

glm::vec2 exact_visible_uv(const HeightField& h, glm::vec2 uv, glm::vec3 V, float height_scale, double steepest_slope)
{
    glm::dvec2 const offset = double(height_scale) * glm::dvec2(V.x, V.y) / double(V.z);
    auto const above = [&](double t) { return t - double(h(glm::vec2(glm::dvec2(uv) + t * offset))); };  // > 0: in the air
    int const samples = 20000;
    if (above(1) <= 0)
        return glm::vec2(glm::dvec2(uv) + offset);
    // above(t) changes by at most `change` for a change of t of 1: a step k where it is a > 0 has
    // the steps within a quarter of a / change of it in the air too, by three quarters of a less
    // the rounding of h's float argument and value: under 1e-4 where |uv| + |offset| <= 64 (a
    // float's step there is 8e-6; skipped only where a > 1e-3), more beyond (red team 44: uvs
    // near 1000 differed), where the march takes every step, as it does for a NaN or an infinity
    double const change = 1 + steepest_slope * glm::length(offset);
    bool const may_skip = steepest_slope > 0 && std::isfinite(change) &&
                          glm::length(glm::dvec2(uv)) + glm::length(offset) <= 64;
    for (int k = 1; k <= samples;) {
        double const t = 1 - double(k) / samples;
        double const a = above(t);
        if (a <= 0) {
            double high = 1 - double(k - 1) / samples, low = t;  // above(high) > 0 >= above(low)
            for (int i = 0; i < 50; ++i) {
                double const mid = 0.5 * (high + low);
                (above(mid) > 0 ? high : low) = mid;
            }
            return glm::vec2(glm::dvec2(uv) + 0.5 * (high + low) * offset);
        }
        int const skipped = may_skip && a > 1e-3 ? int(0.25 * a / change * samples) : 0;
        k += 1 + std::max(0, skipped - 1);
    }
    return uv;  // h >= 0 everywhere: not reached
}

}  // namespace grader
