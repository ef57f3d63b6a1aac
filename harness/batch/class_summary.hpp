// A batch's tables: summary.csv (a row per student: total, each exercise, each test), and
// summary.json (the same, with what was taken from each submission, the failures and the points
// that moved), and changes.txt when points moved.
#pragma once

#include "batch/grade_class.hpp"
#include "rubric/rubric.hpp"

#include <filesystem>

namespace grader {

nlohmann::ordered_json class_summary(const BatchResult& batch, const Rubric& rubric);
void write_class_summary(const BatchResult& batch, const Rubric& rubric, const std::filesystem::path& out);

}  // namespace grader
