// Stage 4 of the flow: the report, written for people and for other tools.
//   report_json        the grader's own format (docs/report-formats.md), written and read back
//   gradescope_report  Gradescope's results.json: tests flattened, named EXERCISE.TEST
//   classroom_report  GitHub Classroom's runner result, the same tests
//   print_terminal_report  a summary per exercise and per failed test
//   write_render_images  the student's render, the reference and their difference, as PNGs
#pragma once

#include "images/png_files.hpp"
#include "judge/results.hpp"
#include "report/report_json.hpp"

#include <filesystem>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

namespace grader {

nlohmann::ordered_json gradescope_report(const Report& report);
nlohmann::ordered_json classroom_report(const Report& report);  // GitHub Classroom's grading reporter

// By default about a screen per exercise that lost points: each failed test's line, the first
// lines of its message and of the compiler's, the rest said to be behind -v (and on the page).
struct TerminalStyle {
    bool color = false;
    bool verbose = false;  // also passed tests, and every line of every message
    bool summary = false;  // one line per exercise, and the total
};
constexpr int message_lines_shown = 8;    // of one test's message, without -v
constexpr int exercise_lines_shown = 20;  // of all its tests' messages together, or of its compiler's
void print_exercise_line(std::FILE* out, const ExerciseResult& exercise, const TerminalStyle& style);
// Text as a terminal should show it when a student's code or files may have made it (an output,
// a message, a compiler's quote of a line, a file's name): control characters, C0 and C1 (an
// escape sequence that would move the cursor, clear the screen or forge a line), as '?'.
std::string printable(std::string text);
void print_terminal_report(std::FILE* out, const Report& report, const TerminalStyle& style);

// Writes FOLDER/EXERCISE/TEST.{student,reference,difference}.png for every render test and
// records the paths in the report; a kept exercise's (grade --reuse) are copied from where its
// earlier report put them.
void write_render_images(Report& report, const PngFiles& png, const std::filesystem::path& folder);
// Points the exercise's render tests at their images in FOLDER/EXERCISE/TEST.*.png, where
// write_render_images puts them (an earlier report's, read back from where it was written).
void point_at_images(ExerciseResult& exercise, const std::filesystem::path& folder);
// Whether the images an earlier report names for the exercise's renders are there (regular files):
// else it cannot be kept.
bool has_its_images(const ExerciseResult& exercise);

}  // namespace grader
