// Charts that do not flatter unfinished code: `grader chart` grades the charted exercises of the
// folder first, and the student's method of one that fails its tests (its timed tests aside: a
// chart of speed shows speed) is drawn apart, grey and hollow, never on the Pareto front
// (ChartSeries::failing), and the chart says so; a series of the student's with no point says why.
#pragma once

#include "charts/chart.hpp"
#include "toolchain/toolchain.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace grader {

// Each exercise of `exercises` (those of the repository's grader.json) that the student's code in
// `source` fails: "fails its tests: N of M passed".
std::map<std::string, std::string> failing_exercises(const Toolchain& toolchain, const std::filesystem::path& source,
                                                     const std::vector<std::string>& exercises);
void mark_what_fails(Chart& chart, const std::map<std::string, std::string>& failing);

}  // namespace grader
