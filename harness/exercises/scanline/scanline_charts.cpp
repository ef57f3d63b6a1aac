// The rasterization family, scanline's part: scanline against the bounding box with barycentrics,
// over the triangle's size.
#include "charts/families.hpp"

#include <fmt/format.h>

namespace grader {

std::vector<Chart> scanline_charts(Measurer& measurer)
{
    Measurement const r = measurer.measure("scanline", "measure_raster");
    Chart triangles{
        .id = "raster_triangles",
        .title = "Rasterization: scanline against the bounding box",
        .x_label = "triangle size (pixels across)",
        .y_label = "time per triangle (microseconds)",
        .log_x = true,
        .log_y = true,
        .caption = "Each triangle covers about a third of its bounding box: the bounding box tests every pixel of it, the "
                   "scanline only those of its spans. Yet the reference scanline, which calls barycentric() for every pixel "
                   "(3D cross products and the degeneracy test), costs several times the bounding box with 2D edge functions: "
                   "the cost per pixel decides, not the pixels tested. Both timed in the same program, interleaved."};
    for (auto [who, o] : {std::pair{"reference", &r.reference}, std::pair{"yours", &r.student}}) {
        if (!*o)
            continue;
        ChartSeries scan{std::string("scanline, ") + who, {}}, box{std::string("bounding box, beside ") + who, {}};
        for (auto const& [k, value] : (*o)->values) {
            double const size = value.at("size");
            scan.points.push_back(cost_on_y(size, timing_from(value.at("scanline")), ""));
            box.points.push_back(cost_on_y(size, timing_from(value.at("bounding_box")), ""));
        }
        triangles.series.push_back(scan);
        triangles.series.push_back(box);
    }
    add_problems(triangles, r);

    return {triangles};
}

}  // namespace grader
