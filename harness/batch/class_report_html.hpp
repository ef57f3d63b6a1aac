// The class report, in HTML that works offline (no script, font or style from elsewhere): an
// index with the score histogram, the pass rate of every test and a row per student, and a page
// per student with what was taken, every test's outcome and the render images side by side.
#pragma once

#include "batch/grade_class.hpp"
#include "rubric/rubric.hpp"

#include <filesystem>

namespace grader {

// Writes OUT/index.html and OUT/students/STUDENT/index.html. `similarity`: what the similarity
// report found (similarity_outcome), linked to OUT/similarity.html when it was written; "" for none.
void write_class_report(const BatchResult& batch, const Rubric& rubric, const std::filesystem::path& out,
                        const std::string& similarity = "");

}  // namespace grader
