// The depth family: the resolution of a 24-bit depth buffer against z_near, from the student's
// projection matrix, and two close planes that z-fight once it is coarser than their gap.
#include "charts/families.hpp"

#include <fmt/format.h>

#include <cmath>

namespace grader {

namespace {

// Window depth d = (z_ndc + 1) / 2 with z_ndc = (m22 z + m32) / (-z): the step of a 24-bit
// buffer at distance `distance` is 2^-24 / |dd/dz| = 2^-23 z^2 / |m32|.
double resolution(const glm::mat4& m, double distance)
{
    return std::ldexp(1.0, -23) * distance * distance / std::max(1e-30, std::abs(double(m[3][2])));
}

// Two planes at distance 100 and 100 + gap, seen through the matrix in float32 and quantised to
// 24 bits as the depth buffer does: the share of 1000 depths across the view where the far
// plane is not behind the near one.
double z_fighting(const glm::mat4& m, float gap)
{
    int fights = 0;
    for (int k = 0; k < 1000; ++k) {
        float const z = -(100.0f + 0.01f * float(k));  // a spread of depths around 100
        auto const window = [&](float depth) {
            glm::vec4 const clip = m * glm::vec4(0, 0, depth, 1);
            float const d = 0.5f * (clip.z / clip.w) + 0.5f;
            return std::lround(double(std::clamp(d, 0.0f, 1.0f)) * ((1 << 24) - 1));
        };
        fights += window(z - gap) <= window(z);
    }
    return fights / 1000.0;
}

}  // namespace

std::vector<Chart> matrices_charts(Measurer& measurer)
{
    Measurement const m = measurer.measure("matrices", "measure_depth");
    Chart res{
        .id = "depth_resolution",
        .title = "Depth precision: the 24-bit buffer's step against z_near (z_far = 1000)",
        .x_label = "z_near",
        .y_label = "smallest depth difference the buffer keeps",
        .log_x = true,
        .log_y = true,
        .caption = "From your perspective() and the reference's (60 degrees, aspect 1): the step grows as 1/z_near at every "
                   "distance. Two surfaces closer than the step at their distance z-fight. The test depth_precision sits at "
                   "z_near 1e-2 to 1e-6."};
    Chart fight{
        .id = "depth_z_fighting",
        .title = "Z-fighting: two planes 0.1 apart at distance 100",
        .x_label = "z_near",
        .y_label = "share of pixels the depth test cannot decide",
        .log_x = true,
        .caption = "Rendered: two tilted planes 0.1 apart, 90 to 110 away, 128x128 with a 24-bit depth buffer, through your "
                   "perspective() and the reference's, drawn in both orders: a pixel whose colour changes with the order z-fights. "
                   "Computed: the same planes at 1000 depths, as the buffer does it (float32, 24 bits). They separate cleanly while "
                   "z_near stays above a few hundredths and fight more and more below."};
    for (auto [name, o] : {std::pair{"reference", &m.reference}, std::pair{"yours", &m.student}}) {
        if (!*o)
            continue;
        ChartSeries near{fmt::format("at distance 10, {}", name), {}}, far{fmt::format("at z_far = 1000, {}", name), {}},
            f{fmt::format("computed, {}", name), {}}, rendered{fmt::format("rendered, {}", name), {}};
        for (auto const& [k, value] : (*o)->values) {
            double const z_near = value.at("z_near");
            glm::mat4 const matrix = decode_mat<4, 4>(value.at("matrix"));
            near.points.push_back({z_near, resolution(matrix, 10), ""});
            far.points.push_back({z_near, resolution(matrix, 1000), ""});
            f.points.push_back({z_near, z_fighting(matrix, 0.1f), ""});
            if (double const share = value.value("rendered_fighting", -1.0); share >= 0)
                rendered.points.push_back({z_near, share, ""});
        }
        res.series.push_back(near);
        res.series.push_back(far);
        fight.series.push_back(f);
        fight.series.push_back(rendered);
    }
    add_problems(res, m);
    add_problems(fight, m);
    return {res, fight};
}

}  // namespace grader
