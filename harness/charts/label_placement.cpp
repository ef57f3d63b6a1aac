#include "label_placement.hpp"

#include <algorithm>
#include <cmath>

namespace grader {

namespace {

// What the frame holds: finite, and far from the doubles' ends, so that padding it stays finite
// (red team 20: 1e308 padded to inf stopped gnuplot)
bool plotted(double v, bool log) { return log ? v >= 1e-200 && v <= 1e200 : std::isfinite(v) && std::abs(v) <= 1e200; }
double scaled(double v, bool log) { return log ? std::log10(v) : v; }

// [lo, hi] padded by 4 % of its span on each side, in the axis's own scale.
void pad(double& lo, double& hi, bool log)
{
    double a = scaled(lo, log), b = scaled(hi, log);
    if (b - a <= 1e-9 * std::max({std::abs(a), std::abs(b), 1e-200})) {  // one value (or two a rounding apart): a span around it
        double const half = log ? 0.5 : std::max(std::abs(a) * 0.5, 0.5);
        a -= half;
        b += half;
    }
    double const margin = 0.04 * (b - a);
    a -= margin;
    b += margin;
    lo = log ? std::pow(10.0, a) : a;
    hi = log ? std::pow(10.0, b) : b;
}

LabelBox box_of(double px, double py, std::size_t characters, LabelSide side)
{
    double const w = label_char_width * double(characters);
    double const baseline = py - label_offset_y;
    double const x0 = side == LabelSide::right ? px + label_offset_x : px - label_offset_x - w;
    return {x0, baseline - label_height * 0.8, x0 + w, baseline + label_height * 0.2};
}

// Over the plot's area, not its axes' numbers; up to the canvas's right edge, which has no numbers.
bool in_place(const LabelBox& b)
{
    double const W = PlotFrame::width, H = PlotFrame::height;
    return b.x0 >= W * PlotFrame::left + 2 && b.x1 <= W - 2 && b.y0 >= H * (1 - PlotFrame::top) - label_height &&
           b.y1 <= H * (1 - PlotFrame::bottom) - 2;
}

}  // namespace

std::pair<double, double> PlotFrame::pixel(double x, double y) const
{
    double const fx = (scaled(x, log_x) - scaled(x_min, log_x)) / (scaled(x_max, log_x) - scaled(x_min, log_x));
    double const fy = (scaled(y, log_y) - scaled(y_min, log_y)) / (scaled(y_max, log_y) - scaled(y_min, log_y));
    return {width * (left + fx * (right - left)), height * (1 - (bottom + fy * (top - bottom)))};
}

bool LabelBox::overlaps(const LabelBox& o) const
{
    return x0 < o.x1 + label_gap && o.x0 < x1 + label_gap && y0 < o.y1 + 1 && o.y0 < y1 + 1;
}

std::vector<double> log_tics(double lo, double hi)
{
    std::vector<double> tics;
    if (!(lo > 0) || !(hi > lo))
        return tics;
    double const decades = std::log10(hi / lo);
    std::vector<std::vector<double>> choices = {{1}, {1, 2, 5}, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
    if (decades <= 2)  // room for more than the powers of ten
        choices.erase(choices.begin());
    for (std::vector<double> const& mantissas : choices) {
        tics.clear();
        for (int e = int(std::floor(std::log10(lo))); e <= int(std::ceil(std::log10(hi))); ++e)
            for (double m : mantissas)
                if (double const t = m * std::pow(10.0, e); t >= lo && t <= hi)
                    tics.push_back(t);
        if (tics.size() >= 3)
            break;
    }
    return tics;
}

std::optional<PlotFrame> frame_of(const Chart& chart)
{
    PlotFrame frame;
    frame.log_x = chart.log_x;
    frame.log_y = chart.log_y;
    bool any = false;
    for (ChartSeries const& s : chart.series)
        for (ChartPoint const& p : s.points) {
            if (!plotted(p.x, chart.log_x) || !plotted(p.y, chart.log_y))
                continue;
            frame.x_min = any ? std::min(frame.x_min, p.x) : p.x;
            frame.x_max = any ? std::max(frame.x_max, p.x) : p.x;
            frame.y_min = any ? std::min(frame.y_min, p.y) : p.y;
            frame.y_max = any ? std::max(frame.y_max, p.y) : p.y;
            any = true;
        }
    if (!any)
        return std::nullopt;
    pad(frame.x_min, frame.x_max, chart.log_x);
    pad(frame.y_min, frame.y_max, chart.log_y);
    return frame;
}

std::vector<std::vector<LabelSide>> place_labels(const Chart& chart, const PlotFrame& frame)
{
    std::vector<LabelBox> placed;
    std::vector<std::vector<LabelSide>> sides;
    for (ChartSeries const& s : chart.series) {
        sides.emplace_back(s.points.size(), LabelSide::left_out);
        for (std::size_t k = 0; k < s.points.size(); ++k) {
            ChartPoint const& p = s.points[k];
            if (p.label.empty() || !plotted(p.x, chart.log_x) || !plotted(p.y, chart.log_y))
                continue;
            auto const [px, py] = frame.pixel(p.x, p.y);
            for (LabelSide side : {LabelSide::right, LabelSide::left}) {
                LabelBox const box = box_of(px, py, p.label.size(), side);
                if (in_place(box) &&
                    std::none_of(placed.begin(), placed.end(), [&](const LabelBox& b) { return b.overlaps(box); })) {
                    placed.push_back(box);
                    sides.back()[k] = side;
                    break;
                }
            }
        }
    }
    return sides;
}

}  // namespace grader
