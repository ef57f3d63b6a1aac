// The way to a file the grader writes under a folder it was given (a report's folder, which a
// submission may have shipped with links in it: red team 10's report/report.json -> another
// student's source): every folder between them made, a link among them removed, never followed,
// and the file itself removed (a hard link to another file would be written through too).
#pragma once

#include <filesystem>

namespace grader {

void clear_way(const std::filesystem::path& root, const std::filesystem::path& file);

}  // namespace grader
