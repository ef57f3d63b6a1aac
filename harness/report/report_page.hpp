// The student's page of one grading: every test of every exercise, a compile error once above its
// exercise's tests (as the compiler printed it), and the renders yours / reference / difference
// side by side, each under a visible caption and a link to the full-size image. `grader grade`
// writes it as OUT/index.html; the class report adds what the batch knows (what was taken, the
// points that moved) and writes it for each student.
#pragma once

#include "judge/results.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <string>

namespace grader {

// A score and the hue of its cell, from red (none) to green (all).
nlohmann::json score_cell(double score, double max_score);

// What student_page.html.mustache shows of a report; image paths relative to `page_folder`.
nlohmann::json report_view(const Report& report, const std::filesystem::path& page_folder);

// The captions of a render's three images, in the order of RenderOutcome's paths.
struct RenderCaption {
    const char* which;    // student, reference, difference
    const char* caption;  // what the page says under it
};
extern const RenderCaption render_captions[3];
// The paths of a render's three images, in that order.
std::array<const std::string*, 3> image_paths(const RenderOutcome& render);

// Writes FOLDER/index.html; returns its path.
std::filesystem::path write_report_page(const Report& report, const std::string& title, const std::filesystem::path& folder);

}  // namespace grader
