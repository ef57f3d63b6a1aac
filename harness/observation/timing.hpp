// A cost timed several times, as a test program writes it for the charts and the charts read it:
// the median, and the middle half of the runs (the first and the third quartile). The charts draw
// that spread as a bar and call a difference between two costs noise where their spreads overlap
// (charts/noise.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

namespace grader {

struct Timing {
    double median = 0, q1 = 0, q3 = 0;
};

Timing timing_of(std::vector<double> samples);        // none: all 0
nlohmann::json timing_json(const std::vector<double>& samples);  // {"median": m, "q1": a, "q3": b}
// The inverse of timing_json; a bare number (a probe that keeps its median only) has no spread.
// Throws nlohmann::json's exceptions on another shape.
Timing timing_from(const nlohmann::json& value);

}  // namespace grader
