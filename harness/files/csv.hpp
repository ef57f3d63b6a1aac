// Comma-separated values as RFC 4180 has them: a field with a comma, a quote or a line break is
// quoted, its quotes doubled. The one writer of the summaries' and the charts' CSV files.
#pragma once

#include <string>
#include <vector>

namespace grader {

std::string csv_field(const std::string& text);
std::string csv_row(const std::vector<std::string>& fields);  // the fields, then "\n"

}  // namespace grader
