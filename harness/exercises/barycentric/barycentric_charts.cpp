// Where barycentric coordinates break: their error against a sliver's aspect ratio.
#include "charts/families.hpp"

#include <cmath>

namespace grader {

namespace {

}  // namespace

std::vector<Chart> barycentric_charts(Measurer& measurer)
{
    Measurement const m = measurer.measure("barycentric", "measure_slivers");
    Chart chart{
        .id = "barycentric_slivers",
        .title = "Barycentric coordinates of slivers: error against the aspect ratio",
        .x_label = "height / base of the triangle",
        .y_label = "largest error of the coordinates",
        .log_x = true,
        .log_y = true,
        .caption = "The centroid of slivers of base 1 placed at (100, 200, 300), against its exact coordinates (1/3 each): a float "
                   "near 200 is only good to 1.5e-5, so the point and the vertices move by that much, and the error grows as "
                   "1/height until no digit is right; below that the vertices round onto one line and the contract's relative "
                   "epsilon gives nullopt (drawn at 1e-9). Near the origin the same slivers hold to 1e-6 (the test huge_and_tiny); "
                   "the test degenerate keeps a sliver of 1e-3."};
    for (auto [name, o] : {std::pair{"reference", &m.reference}, std::pair{"yours", &m.student}}) {
        if (!*o)
            continue;
        ChartSeries s{name, {}};
        for (auto const& [k, value] : (*o)->values) {
            double const h = value.at("height");
            if (value.at("bary").is_null()) {
                s.points.push_back({h, 1e-9, "nullopt"});
                continue;
            }
            glm::dvec3 const got(decode_vec<3, float>(value.at("bary")));
            glm::dvec3 const e = glm::abs(got - glm::dvec3(1.0 / 3));  // the point meant: the centroid
            double const error = std::max({e.x, e.y, e.z});
            s.points.push_back({h, std::isfinite(error) ? std::max(error, 1e-9) : 1e3, ""});
        }
        chart.series.push_back(s);
    }
    add_problems(chart, m);
    return {chart};
}

}  // namespace grader
