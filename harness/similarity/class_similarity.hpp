// Stage 4 of a batch (and `grader similarity` on its own): each file of each exercise, compared
// across the class (similarity.hpp), against the stub in exercises/ and the reference in
// solutions/ (a student kit has none: then nothing is called a leak). The files compared in
// parallel, one sim at a time per core.
#pragma once

#include "rubric/rubric.hpp"
#include "similarity/similarity.hpp"
#include "toolchain/toolchain.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace grader {

struct ComparedFile {
    SimilarityInput input;  // the texts compared (the report shows two side by side)
    FileSimilarity result;
};

struct ClassSimilarity {
    double threshold = 0.6;
    std::size_t submissions = 0;
    std::vector<ComparedFile> files;  // in the rubric's order, each exercise's files in order
    double seconds = 0;
    std::string tool;                 // "sim_c++ and sim_c (similarity-tester)"
};

struct StudentFolder {
    std::string student;
    std::filesystem::path folder;  // laid out like exercises/: scanline.cpp, shaders/phong.glsl
};

// Whether `folder` is a batch's output folder (its summary.json and students/).
bool is_graded_folder(const std::filesystem::path& folder);

// The submissions of a batch's output folder (students/NAME/submission/), or, for any other
// folder, of a class folder, taken as the batch takes them into `taken_into` (made empty). A
// submission that cannot be taken is left out, and `not_taken` says why ("NAME: ...").
std::vector<StudentFolder> submissions_to_compare(const std::filesystem::path& folder,
                                                  const std::filesystem::path& taken_into,
                                                  std::vector<std::string>& not_taken);

ClassSimilarity compare_class(const std::vector<StudentFolder>& submissions, const Rubric& rubric,
                              const Toolchain& toolchain, const std::vector<std::string>& exercises,
                              const SimOptions& options, int jobs = 0);

}  // namespace grader
