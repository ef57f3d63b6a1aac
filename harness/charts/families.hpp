// The method families `grader chart` measures; each exercise adds its charts to one (ExerciseSpec::charts).
#pragma once

#include "charts/chart.hpp"
#include "charts/measure.hpp"
#include "observation/codec.hpp"

#include <string>
#include <vector>

namespace grader {

// Notes on the chart for a measurement that failed on one side.
void add_problems(Chart& chart, const Measurement& measurement);

struct ChartFamily {
    struct Part {
        std::string exercise;
        std::vector<Chart> (*make)(Measurer&);
    };
    std::string name;
    std::vector<Part> parts;  // the exercises' parts, in the catalog's order
    std::vector<Chart> charts(Measurer& measurer) const;
    std::vector<std::string> exercises() const;
};
// The families the exercises draw charts in (ExerciseSpec::charts), in the order of their first exercise.
const std::vector<ChartFamily>& chart_families();

}  // namespace grader
