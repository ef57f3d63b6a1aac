// An exercise whose files are the stubs as handed out is graded on the public cases under any seed
// (handed_out_untouched, grade_submission.hpp): its results are the same for every student who
// left it untouched, and a class grades it once. The first grading stores its results, with its
// images, in the class's shared build cache (grader batch's, grade --cache), under the exercise's
// input key (grade/exercise_input_key.hpp: the grader, the rubric's part, the confinement, the
// seed, the files); the next ones take them, nothing built or run. Only untouched stubs are kept
// there, and a dependent's only where its prerequisites' files are the stubs too: nothing of any
// student's, no other exercise could share a key (each student's seed is their own), and the
// entries are at most one for each exercise, grader, rubric and confinement (they are not counted
// in the cache's bound: a few kilobytes each). The folder is the grader's, out of every confined
// process's sight; an entry that does not read back whole is removed, and its exercise graded;
// what a grading killed as it stored left is removed after an hour.
#pragma once

#include "images/png_files.hpp"
#include "judge/results.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace grader {

// The stored results for this exercise and key, marked kept (from the class), their images' paths
// in `folder`; none when there are none that read back whole.
std::optional<ExerciseResult> stored_stub_results(const std::filesystem::path& folder, const std::string& exercise,
                                                  const std::string& input_key);
// Stores a grading's results of an untouched stub, its images written from memory; an entry
// already there (another grader beside this one) stays.
void store_stub_results(const std::filesystem::path& folder, const ExerciseResult& results, const PngFiles& png);

}  // namespace grader
