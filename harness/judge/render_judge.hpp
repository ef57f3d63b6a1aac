// A render test judged: the student's image against the reference's, under the rubric's image
// tolerance (images/compare_images.hpp), with the metrics written out. For the exercises that render.
#pragma once

#include "verdict.hpp"

#include <string>

namespace grader {

Verdict judge_render_image(const std::string& description, const JudgeInput& input);

}  // namespace grader
