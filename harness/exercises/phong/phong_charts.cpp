// The shading family: flat, Gouraud and Phong shading against the converged image, over the
// sphere's tessellation, and what a frame costs.
#include "charts/families.hpp"

#include <fmt/format.h>

#include <map>

namespace grader {

std::vector<Chart> phong_charts(Measurer& measurer)
{
    Measurement const m = measurer.measure("phong", "measure_shading");
    Chart chart{
        .id = "shading",
        .title = "Shading: error against the converged image, against the cost of a frame",
        .x_label = "cost of a 128x128 frame (ms, yours and the reference's interleaved)",
        .y_label = "mean difference to Phong at 256 slices (levels of 255)",
        .log_x = true,
        .log_y = true,
        .pareto = true,
        .caption = "The sphere of render_phong at 4 to 64 slices. Flat shading converges slowly (its facets); Gouraud misses "
                   "the highlight until the vertices are dense enough to catch it; Phong is close from 12 slices on, for little "
                   "more per frame: the render tests' 16 slices sit where Gouraud and Phong still differ visibly."};
    for (auto [who, o] : {std::pair{"reference", &m.reference}, std::pair{"yours", &m.student}}) {
        if (!*o)
            continue;
        std::map<std::string, ChartSeries> by_shading;
        for (auto const& [k, value] : (*o)->values) {
            std::string const shading = value.at("shading");
            // costs come from the student's run, which timed both programs interleaved
            json const* frame = &value.at("frame_ms");
            if (m.student && m.student->values.count(k))
                frame = &m.student->values.at(k).at("frame_ms");
            std::string const key = std::string(who) == "yours" ? "yours" : (frame->contains("reference") ? "reference" : "yours");
            if (!frame->contains(key))
                continue;
            ChartSeries& s = by_shading[shading];
            s.name = shading + ", " + who;
            s.points.push_back(cost_on_x(timing_from(frame->at(key)), std::max(1e-3, value.at("error").get<double>()),
                                         fmt::format("{}", value.at("slices").get<int>())));
        }
        for (auto& [shading, s] : by_shading)
            chart.series.push_back(s);
    }
    add_problems(chart, m);
    return {chart};
}

}  // namespace grader
