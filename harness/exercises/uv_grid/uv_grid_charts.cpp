// The grid resolution family: how far the sphere's grid is from the sphere, against what it
// costs to draw, over Nu x Nv.
#include "charts/families.hpp"

#include <fmt/format.h>

#include <cmath>

namespace grader {

namespace {

// The largest distance from the grid's triangles to the unit sphere (at their centres and the
// middles of their edges, where the chords sag most).
double largest_distance(const json& value)
{
    auto const positions = decode_vector(value.at("position"), [](const json& p) { return decode_vec<3, float>(p); });
    auto const triangles = decode_vector(value.at("connectivity"), [](const json& t) { return decode_vec<3, int>(t); });
    double largest = 0;
    for (glm::ivec3 const& t : triangles) {
        glm::dvec3 const a(positions.at(t.x)), b(positions.at(t.y)), c(positions.at(t.z));
        for (glm::dvec3 const& q : {(a + b + c) / 3.0, (a + b) / 2.0, (b + c) / 2.0, (c + a) / 2.0})
            largest = std::max(largest, std::abs(1.0 - glm::length(q)));
    }
    return largest;
}

enum class Axis { cost, vertices, image };

ChartSeries series(const std::string& name, const TestObservations& o, Axis axis)
{
    ChartSeries s{name, {}, true};
    for (auto const& [k, value] : o.values) {
        int const nu = value.at("Nu"), nv = value.at("Nv");
        if (axis == Axis::image) {
            double const e = value.value("image_error", -1.0);
            if (e >= 0)
                s.points.push_back({double(nu * nv), std::max(e, 1e-3), fmt::format("{}x{}", nu, nv)});
            continue;
        }
        double const error = largest_distance(value);
        std::string const label = fmt::format("{}x{}", nu, nv);
        s.points.push_back(axis == Axis::cost ? cost_on_x(timing_from(value.at("draw_ms")), error, label)
                                              : ChartPoint{double(nu * nv), error, label});
    }
    return s;
}

}  // namespace

std::vector<Chart> uv_grid_charts(Measurer& measurer)
{
    Measurement const m = measurer.measure("uv_grid", "measure_grid");
    Chart cost{
        .id = "grid_cost",
        .title = "Grid resolution: distance to the sphere against the cost of drawing",
        .x_label = "cost of drawing the grid, 256x256 (ms)",
        .y_label = "largest distance from the grid to the sphere",
        .log_x = true,
        .log_y = true,
        .pareto = true,
        .caption = "The unit sphere as the notes' grid, Nu x (Nu/2 + 1): the chords' sag falls as 1/N^2 while the cost of a frame "
                   "grows with the triangles (slowly: below a few thousand triangles a frame costs its fixed overheads, and the "
                   "noise of this machine shows). Below 16x9 the sphere is visibly a polygon at 64x64; the render tests use 16x9 "
                   "to 24x13."};
    Chart error{
        .id = "grid_error",
        .title = "Grid resolution: distance to the sphere against the number of vertices",
        .x_label = "vertices (Nu x Nv)",
        .y_label = "largest distance from the grid to the sphere",
        .log_x = true,
        .log_y = true,
        .caption = "The same grids: the error halves each time the vertices are multiplied by four (second order)."};
    Chart image{
        .id = "grid_image_error",
        .title = "Grid resolution: the image against the converged one",
        .x_label = "vertices (Nu x Nv)",
        .y_label = "mean difference to the sphere at 256x129, 256x256 pixels (levels of 255)",
        .log_x = true,
        .log_y = true,
        .caption = "What the eye sees: the checkered sphere's image against the same at 256x129. The silhouette's facets dominate "
                   "the error of coarse grids; past 32x17 the difference is under a level on average."};
    for (auto [name, o] : {std::pair{"reference", &m.reference}, std::pair{"yours", &m.student}})
        if (*o) {
            cost.series.push_back(series(name, **o, Axis::cost));
            error.series.push_back(series(name, **o, Axis::vertices));
            image.series.push_back(series(name, **o, Axis::image));
        }
    add_problems(cost, m);
    add_problems(error, m);
    add_problems(image, m);
    return {cost, error, image};
}

}  // namespace grader
