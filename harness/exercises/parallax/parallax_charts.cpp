// The parallax family: error against the exact visible point versus cost per frame, over the
// number of steps; and where the first-order formula breaks, as the view grazes.
#include "charts/families.hpp"

#include "exercises/parallax/parallax_cases.hpp"
#include "scenes/height_field.hpp"

#include <fmt/format.h>

#include <cmath>

namespace grader {

namespace {

using namespace cases::parallax;

// The mean distance, in uv, from the answers to the exact visible points.
double mean_error(const json& uvs, float degrees, int steps)
{
    std::vector<Case> const cases = measurement_cases(degrees, steps);
    double sum = 0;
    for (std::size_t k = 0; k < cases.size(); ++k) {
        glm::vec2 const got = decode_vec<2, float>(uvs.at(k));
        Case const& c = cases[k];
        double const e =
            glm::length(got - exact_visible_uv(two_bumps, c.uv, c.V, c.height_scale, two_bumps_steepest_slope));
        sum += std::isfinite(e) ? e : 1.0;
    }
    return sum / double(cases.size());
}

// Accuracy from the run of `o`; cost from `timing` (the student's run, which timed both programs
// interleaved) under the key `who`.
ChartSeries steps_series(const std::string& name, const TestObservations& o, const TestObservations& timing,
                         const std::string& who)
{
    ChartSeries series{name, {}, false};
    for (auto const& [k, value] : o.values) {
        json const& frame = timing.values.count(k) ? timing.values.at(k).at("frame_ms") : value.at("frame_ms");
        if (!frame.contains(who))
            continue;
        int const steps = value.at("steps");
        double error = 0;
        float const angles[] = {45, 60, 72};
        for (int a = 0; a < 3; ++a)
            error += mean_error(value.at("uv").at(a), angles[a], steps) / 3;
        series.points.push_back(cost_on_x(timing_from(frame.at(who)), error,
                                          steps == 0 ? std::string("first order") : fmt::format("{} steps", steps)));
    }
    return series;
}

void angle_series(const std::string& who, const TestObservations& o, Chart& chart)
{
    ChartSeries first{"first order, " + who, {}}, steep{"steep, 32 steps, " + who, {}};
    for (auto const& [k, value] : o.values) {
        float const degrees = value.at("degrees");
        first.points.push_back({degrees, std::max(1e-6, mean_error(value.at("first_order"), degrees, 0)), ""});
        steep.points.push_back({degrees, std::max(1e-6, mean_error(value.at("steep"), degrees, 32)), ""});
    }
    chart.series.push_back(first);
    chart.series.push_back(steep);
}

}  // namespace

std::vector<Chart> parallax_charts(Measurer& measurer)
{
    Chart steps{
        .id = "parallax_steps",
        .title = "Parallax: error against cost, over the number of steps",
        .x_label = "cost of a 256x256 frame (ms, median of 15, yours and the reference's interleaved)",
        .y_label = "mean distance to the exact visible point (uv)",
        .log_y = true,
        .pareto = true,
        .caption = "Two bumps, seen at 45, 60 and 72 degrees (300 fragments). The first-order offset is cheap and far off; the "
                   "march from the top converges as the steps grow, at a cost that grows with them. The grey line is the Pareto "
                   "front: the methods no other beats on both cost and error."};
    Measurement const m = measurer.measure("parallax", "measure_parallax_steps");
    // the costs of both come from the student's program, which timed the two interleaved
    if (m.reference && m.student)
        steps.series.push_back(steps_series("reference", *m.reference, *m.student, "reference"));
    else if (m.reference)
        steps.series.push_back(steps_series("reference", *m.reference, *m.reference, "yours"));
    if (m.student)
        steps.series.push_back(steps_series("yours", *m.student, *m.student, "yours"));
    add_problems(steps, m);

    Chart angles{
        .id = "parallax_angles",
        .title = "Parallax: where the first-order formula breaks",
        .x_label = "angle between the view and the normal (degrees)",
        .y_label = "mean distance to the exact visible point (uv)",
        .log_y = true,
        .caption = "The first-order error grows with tan(angle) until the clamp of V.z (at 84 degrees) caps the offset; the march "
                   "stays accurate until the relief hides itself at grazing angles; beyond 84 degrees the exact offset runs off "
                   "to tens of uvs and both are far. The grazing tests sit at 84 to 90 degrees."};
    Measurement const a = measurer.measure("parallax", "measure_parallax_angles");
    if (a.reference)
        angle_series("reference", *a.reference, angles);
    if (a.student)
        angle_series("yours", *a.student, angles);
    add_problems(angles, a);
    return {steps, angles};
}

}  // namespace grader
