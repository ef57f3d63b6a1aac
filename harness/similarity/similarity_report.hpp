// The similarity report: OUT/similarity.html (a page of the class report: the submissions close
// to the reference, then each file's pairs, the most similar first), OUT/similarity/ (two files
// side by side, their shared passages marked, for each flagged pair), similarity.csv and
// similarity.json (every pair kept, with the threshold).
#pragma once

#include "similarity/class_similarity.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace grader {

// Why OUT/similarity/ cannot be the report's pages folder: it is there and the report did not make
// it (a class folder called similarity, red team 21). Then nothing of it is touched.
std::optional<std::string> pages_folder_problem(const std::filesystem::path& out);

// `in_class_report`: the page links back to OUT/index.html. Throws std::runtime_error with
// pages_folder_problem's message.
void write_similarity_report(const ClassSimilarity& similarity, const std::filesystem::path& out, bool in_class_report);

// "3 pairs at or above 60 %, 1 submission close to the reference"; the problems on lines of their own.
std::string similarity_outcome(const ClassSimilarity& similarity);

}  // namespace grader
