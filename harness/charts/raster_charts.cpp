// The rasterization family: scanline against the bounding box with barycentrics, over the
// triangle's size; Bresenham's integer loop against the notes' float one, over the line's length.
#include "charts/families.hpp"

#include <fmt/format.h>

namespace grader {

std::vector<Chart> raster_charts(Measurer& measurer)
{
    Measurement const r = measurer.measure("scanline", "measure_raster");
    Chart triangles{"raster_triangles", "rasterization", "Rasterization: scanline against the bounding box",
                    "triangle size (pixels across)", "time per triangle (microseconds)", true, true, {}, false,
                    "Each triangle covers about a third of its bounding box: the bounding box tests every pixel of it, the "
                    "scanline only those of its spans. Yet the reference scanline, which calls barycentric() for every pixel "
                    "(3D cross products and the degeneracy test), costs several times the bounding box with 2D edge functions: "
                    "the cost per pixel decides, not the pixels tested. Both timed in the same program, interleaved.",
                    {}};
    for (auto [who, o] : {std::pair{"reference", &r.reference}, std::pair{"yours", &r.student}}) {
        if (!*o)
            continue;
        ChartSeries scan{std::string("scanline, ") + who, {}}, box{std::string("bounding box, beside ") + who, {}};
        for (auto const& [k, value] : (*o)->values) {
            double const size = value.at("size");
            scan.points.push_back({size, value.at("scanline").get<double>(), ""});
            box.points.push_back({size, value.at("bounding_box").get<double>(), ""});
        }
        triangles.series.push_back(scan);
        triangles.series.push_back(box);
    }
    add_problems(triangles, r);

    Measurement const l = measurer.measure("bresenham", "measure_lines");
    Chart cost{"bresenham_cost", "rasterization", "Bresenham: the integer loop against the notes' float loop",
               "line length (pixels)", "time per line (microseconds)", true, true, {}, false,
               "Timed in the same program, interleaved: the reference's integer loop pays for walking from the lower end and "
               "reversing, the float loop for nothing; both are linear in the length.",
               {}};
    Chart error{"bresenham_error", "rasterization", "Bresenham: distance to the ideal line over long lines",
                "line length (pixels)", "largest distance from a pixel to the ideal line", true, false, {}, false,
                "The integer loop stays within 1/2 at any length (the contract); the notes' float error term drifts as it "
                "accumulates, and from about 10^5 pixels its pixels leave the 1/2 band (the test long_lines stops at 1000).",
                {}};
    for (auto [who, o] : {std::pair{"reference", &l.reference}, std::pair{"yours", &l.student}}) {
        if (!*o)
            continue;
        ChartSeries integer_cost{std::string("integer, ") + who, {}}, float_cost{std::string("float, beside ") + who, {}};
        ChartSeries integer_error = integer_cost, float_error = float_cost;
        for (auto const& [k, value] : (*o)->values) {
            double const length = value.at("length");
            integer_cost.points.push_back({length, value.at("yours").at("us").get<double>(), ""});
            float_cost.points.push_back({length, value.at("float").at("us").get<double>(), ""});
            integer_error.points.push_back({length, value.at("yours").at("distance").get<double>(), ""});
            float_error.points.push_back({length, value.at("float").at("distance").get<double>(), ""});
        }
        cost.series.insert(cost.series.end(), {integer_cost, float_cost});
        error.series.insert(error.series.end(), {integer_error, float_error});
    }
    add_problems(cost, l);
    add_problems(error, l);
    return {triangles, cost, error};
}

}  // namespace grader
