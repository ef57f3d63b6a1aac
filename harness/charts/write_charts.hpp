// The charts as files: charts.json (everything), ID.csv, ID.png and ID.svg drawn by gnuplot, and
// index.html, one page that shows them all (it works offline: the images sit beside it).
#pragma once

#include "chart.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct ChartFiles {
    std::vector<std::filesystem::path> written;
    std::string gnuplot_problem;  // why images are missing (a line per chart that gnuplot could not draw), or empty
};

ChartFiles write_charts(const std::vector<Chart>& charts, const std::filesystem::path& folder, const std::string& source);

}  // namespace grader
