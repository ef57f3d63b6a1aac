// The rasterization family, Bresenham's part: the integer loop against the notes' float one, over
// the line's length, in cost and in distance to the ideal line.
#include "charts/families.hpp"

#include <fmt/format.h>

namespace grader {

std::vector<Chart> bresenham_charts(Measurer& measurer)
{
    Measurement const l = measurer.measure("bresenham", "measure_lines");
    Chart cost{
        .id = "bresenham_cost",
        .title = "Bresenham: the integer loop against the notes' float loop",
        .x_label = "line length (pixels)",
        .y_label = "time per line (microseconds)",
        .log_x = true,
        .log_y = true,
        .caption = "Timed in the same program, interleaved: the reference's integer loop pays for walking from the lower end and "
                   "reversing, the float loop for nothing; both are linear in the length."};
    Chart error{
        .id = "bresenham_error",
        .title = "Bresenham: distance to the ideal line over long lines",
        .x_label = "line length (pixels)",
        .y_label = "largest distance from a pixel to the ideal line",
        .log_x = true,
        .caption = "The integer loop stays within 1/2 at any length (the contract); the notes' float error term drifts as it "
                   "accumulates, and from about 10^5 pixels its pixels leave the 1/2 band (the test long_lines stops at 1000)."};
    for (auto [who, o] : {std::pair{"reference", &l.reference}, std::pair{"yours", &l.student}}) {
        if (!*o)
            continue;
        ChartSeries integer_cost{std::string("integer, ") + who, {}}, float_cost{std::string("float, beside ") + who, {}};
        ChartSeries integer_error = integer_cost, float_error = float_cost;
        for (auto const& [k, value] : (*o)->values) {
            double const length = value.at("length");
            integer_cost.points.push_back(cost_on_y(length, timing_from(value.at("yours").at("us")), ""));
            float_cost.points.push_back(cost_on_y(length, timing_from(value.at("float").at("us")), ""));
            integer_error.points.push_back({length, value.at("yours").at("distance").get<double>(), ""});
            float_error.points.push_back({length, value.at("float").at("distance").get<double>(), ""});
        }
        cost.series.insert(cost.series.end(), {integer_cost, float_cost});
        error.series.insert(error.series.end(), {integer_error, float_error});
    }
    add_problems(cost, l);
    add_problems(error, l);
    return {cost, error};
}

}  // namespace grader
