// The class report, in HTML that works offline (no script, font or style from elsewhere): an
// index with the score histogram, the pass rate of every test and a row per student, and a page
// per student with what was taken, every test's outcome and the render images side by side.
#pragma once

#include "batch/grade_class.hpp"
#include "rubric/rubric.hpp"

#include <filesystem>

namespace grader {

// The class report's other pages, which its index links to.
struct ClassPages {
    std::string similarity;  // what the similarity report found (similarity_outcome), "" for none;
                             // linked to OUT/similarity.html when that was written
    int speed_charts = 0;    // the charts of OUT/speed.html (class_speed_chart.hpp), 0 for none
};

// Writes OUT/index.html and OUT/students/STUDENT/index.html.
void write_class_report(const BatchResult& batch, const Rubric& rubric, const std::filesystem::path& out,
                        const ClassPages& pages = {});

}  // namespace grader
