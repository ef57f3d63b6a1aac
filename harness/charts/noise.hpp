// Where a chart's costs differ by less than the noise of their measurement. Two timed costs at the
// same place of the other axis (the same label, or the same value where the points have none), of
// two series, whose spreads (the middle half of their runs) overlap: their difference is noise, and
// the chart says how many of the pairs it compares are, naming some, in Chart::noise. The bars are
// drawn for every timed cost (write_charts.cpp).
#pragma once

#include "charts/chart.hpp"

namespace grader {

void mark_noise(Chart& chart);

}  // namespace grader
