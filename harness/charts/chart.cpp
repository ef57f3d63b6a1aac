#include "chart.hpp"

#include <algorithm>

namespace grader {

ChartPoint cost_on_x(const Timing& cost, double y, std::string label)
{
    return {.x = cost.median, .y = y, .label = std::move(label), .x_spread = Spread{cost.q1, cost.q3}};
}

ChartPoint cost_on_y(double x, const Timing& cost, std::string label)
{
    return {.x = x, .y = cost.median, .label = std::move(label), .y_spread = Spread{cost.q1, cost.q3}};
}

bool is_students(const ChartSeries& series)
{
    std::string const& n = series.name;
    return n == "yours" || (n.size() > 7 && n.compare(n.size() - 7, 7, ", yours") == 0);
}

std::vector<ChartPoint> pareto_front(const std::vector<ChartSeries>& series)
{
    std::vector<ChartPoint> all;
    for (ChartSeries const& s : series)
        for (ChartPoint p : s.failing.empty() ? s.points : std::vector<ChartPoint>{}) {
            p.label = s.name + ", " + p.label;
            all.push_back(p);
        }
    std::sort(all.begin(), all.end(), [](const ChartPoint& a, const ChartPoint& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
    std::vector<ChartPoint> front;
    for (ChartPoint const& p : all)
        if (front.empty() || p.y < front.back().y)
            front.push_back(p);
    return front;
}

}  // namespace grader
