// Under a seed, a render test's scene is moved and its reference drawn anew (cases/variation.hpp).
// An image nearer the public scene's reference (reference_images/, in the kit) than this scene's is
// the public image handed back, or a scene the student's code did not draw: it scores nothing,
// whatever partial credit its likeness to this scene's reference would give.
#pragma once

#include "judge/judge_exercise.hpp"

#include <vector>

namespace grader {

// public_references: the exercise's unseeded observations, with the committed images.
void refuse_public_renders(std::vector<TestResult>& results, const ReferenceObservations& public_references,
                           const RubricExercise& rubric);

}  // namespace grader
