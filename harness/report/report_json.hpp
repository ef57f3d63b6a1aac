// The grader's report as JSON (docs/report-formats.md), both ways: what `grader grade` writes,
// and what the batch, the summaries, `grader merge` and the class report read back. One model
// (judge/results.hpp) on both sides; reading is strict (files/strict_json.hpp): a key missing or
// of another type is an error naming the file and the key, never a silent 0.
#pragma once

#include "judge/results.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace grader {

nlohmann::ordered_json json_report(const Report& report);
// `file` names where it came from, in the errors; throws JsonShapeError
Report report_from_json(const nlohmann::json& json, const std::string& file);
// none when the file is not there; throws JsonShapeError when it is not a report
std::optional<Report> read_report(const std::filesystem::path& path);
void write_report(const Report& report, const std::filesystem::path& path);

}  // namespace grader
