#include "families.hpp"

namespace grader {

void add_problems(Chart& chart, const Measurement& measurement)
{
    if (!measurement.reference_problem.empty())
        chart.notes.push_back("the reference could not be measured: " + measurement.reference_problem);
    if (!measurement.student_problem.empty())
        chart.notes.push_back("your code could not be measured: " + measurement.student_problem);
}

const std::vector<ChartFamily>& chart_families()
{
    static std::vector<ChartFamily> const families = {
        {"parallax", parallax_charts},
        {"shading", shading_charts},
        {"rasterization", raster_charts},
        {"grid", grid_charts},
        {"normals", normals_charts},
        {"depth", depth_charts},
        {"barycentric", barycentric_charts},
    };
    return families;
}

}  // namespace grader
