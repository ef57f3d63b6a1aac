// Where the points' labels go on a chart. gnuplot places a label where it is told and never moves
// one off another ("64 ste" under "128 steps", "1212" at the edge), so write_charts.cpp fixes the
// plot's frame (its margins and ranges) and places every label first: beside its point, to the
// right, else to the left, where it overlaps no label placed before it and stays over the plot
// (clear of the axes' numbers) and on the canvas;
// else it is left out of the picture (charts.json and the CSV keep every label).
#pragma once

#include "charts/chart.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace grader {

// The plot's area, in pixels of the canvas (0, 0 at its top left), and its axes' ranges.
struct PlotFrame {
    static constexpr int width = 880, height = 560;
    static constexpr double left = 0.09, right = 0.95, bottom = 0.30, top = 0.90;  // of the canvas ("at screen")
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
    bool log_x = false, log_y = false;
    std::pair<double, double> pixel(double x, double y) const;
};

// A label's box, in pixels: its font is 8 points (write_charts.cpp's `font ',8'`), its text
// starts 0.6 characters of the canvas's 10-point font right of and above its point (or ends as far
// left of it).
struct LabelBox {
    double x0, y0, x1, y1;
    bool overlaps(const LabelBox& other) const;  // or comes nearer than label_gap: "4x34x3" reads as one
};
constexpr double label_gap = 4.0;
constexpr double label_char_width = 5.0;  // an 8-point sans character, generously
constexpr double label_height = 10.0;
constexpr double label_offset_x = 6.0, label_offset_y = 7.0;

// A logarithmic axis's tics over [lo, hi]: the powers of ten over more than two decades; else 1,
// 2 and 5 times them, or every digit where those would be fewer than three (a range within a
// decade). For gnuplot's `set xtics (...)`.
std::vector<double> log_tics(double lo, double hi);

// The frame around every finite point (positive where the axis is logarithmic), padded; none when
// the chart has no such point.
std::optional<PlotFrame> frame_of(const Chart& chart);

enum class LabelSide { right, left, left_out };
// Per series, per point: where its label goes. A point without a label is left_out.
std::vector<std::vector<LabelSide>> place_labels(const Chart& chart, const PlotFrame& frame);

}  // namespace grader
