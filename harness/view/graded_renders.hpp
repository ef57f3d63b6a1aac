// What `grader view` shows of an exercise it cannot draw live: the grader grades the exercise
// (its report on the terminal and in --out, as `grader grade` writes it) and the viewer loads each render
// test's images, yours, the reference's and the difference, from the report.
#pragma once

#include "images/image.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct GradedRender {
    std::string test;
    std::string verdict;  // "passed 2/2", "failed 0.4/2: ..."
    Image student, reference, difference;  // empty where the grading made none (the program crashed)
};

struct GradedRenders {
    int grader_status = 0;             // the grader's exit status
    std::vector<GradedRender> renders;  // in the report's order
};

// Runs `GRADER grade --exercise EXERCISE [--source SOURCE] --out REPORT_FOLDER` and reads what it
// wrote: each render test's (render_*) images, and where the grading drew nothing, the
// committed reference, REFERENCE_IMAGES/TEST.png. Throws std::runtime_error when the grader cannot
// run or writes no report.
GradedRenders grade_and_load_renders(const std::filesystem::path& grader, const std::string& exercise,
                                     const std::string& source, const std::filesystem::path& report_folder,
                                     const std::filesystem::path& reference_images,
                                     const std::filesystem::path& png_module);

}  // namespace grader
