// The method families `grader chart` measures, one file each, and the command's flow.
#pragma once

#include "charts/chart.hpp"
#include "charts/measure.hpp"
#include "observation/codec.hpp"

#include <string>
#include <vector>

namespace grader {

std::vector<Chart> parallax_charts(Measurer& measurer);
std::vector<Chart> grid_charts(Measurer& measurer);
std::vector<Chart> normals_charts(Measurer& measurer);
std::vector<Chart> depth_charts(Measurer& measurer);
std::vector<Chart> barycentric_charts(Measurer& measurer);
std::vector<Chart> shading_charts(Measurer& measurer);
std::vector<Chart> raster_charts(Measurer& measurer);

// Notes on the chart for a measurement that failed on one side.
void add_problems(Chart& chart, const Measurement& measurement);

struct ChartFamily {
    std::string name;
    std::vector<Chart> (*charts)(Measurer&);
};
const std::vector<ChartFamily>& chart_families();

}  // namespace grader
