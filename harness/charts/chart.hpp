// A chart of one method family: series of (x, y) points, e.g. cost against error, for the
// reference solution and for the graded source, with the Pareto front of the cost/error ones.
#pragma once

#include "observation/timing.hpp"

#include <optional>
#include <string>
#include <vector>

namespace grader {

// A timed coordinate's middle half of the runs (observation/timing.hpp): drawn as a bar, and
// where two overlap their difference is noise (charts/noise.hpp).
struct Spread {
    double low = 0, high = 0;
};

struct ChartPoint {
    double x = 0, y = 0;
    std::string label;  // what the point is (steps 8, Nu = 16, ...)
    std::optional<Spread> x_spread = {}, y_spread = {};
};
// A point whose cost, timed, is its x (or its y).
ChartPoint cost_on_x(const Timing& cost, double y, std::string label);
ChartPoint cost_on_y(double x, const Timing& cost, std::string label);

struct ChartSeries {
    std::string name;
    std::vector<ChartPoint> points;
    bool lines = true;  // joined in order
    // the student's method, when its exercise fails its tests ("fails its tests: 3 of 10 passed"):
    // drawn apart (grey, hollow), never on the Pareto front, whatever it costs
    std::string failing = {};
};
// A series of the student's method: "yours", or "NAME, yours" ("float, beside yours" is the
// harness's, timed in the student's program).
bool is_students(const ChartSeries& series);

struct Chart {
    std::string id;       // the file names: ID.png, ID.svg, ID.csv
    std::string family;   // parallax, grid, shading, ...: its exercise's declaration (ExerciseSpec::charts)
    std::string exercise;  // the exercise that declares it
    std::string title, x_label, y_label;
    bool log_x = false, log_y = false;
    std::vector<ChartSeries> series;
    bool pareto = false;  // x is a cost and y an error: mark the points no other beats on both
    std::string caption;  // what to read in it, for the page
    std::vector<std::string> notes;  // what went wrong measuring (the student's program crashed...)
    std::string noise = {};          // which costs differ by less than their spread (charts/noise.hpp)
};

// The points of the series that no other point beats on both x and y (lower is better), by x; a
// failing series has no part in it.
std::vector<ChartPoint> pareto_front(const std::vector<ChartSeries>& series);

}  // namespace grader
