// One judge per exercise: it compares a test's observed values with the reference solution's
// on the same cases, under the rubric's tolerance, or checks properties where the contract
// accepts several answers.
#pragma once

#include "verdict.hpp"

namespace grader {

Verdict judge_barycentric(const JudgeInput& input);
Verdict judge_bresenham(const JudgeInput& input);
Verdict judge_scanline(const JudgeInput& input);
Verdict judge_matrices(const JudgeInput& input);
Verdict judge_phong(const JudgeInput& input);
Verdict judge_normals(const JudgeInput& input);
Verdict judge_uv_grid(const JudgeInput& input);
Verdict judge_parallax(const JudgeInput& input);
Verdict judge_tangent_space(const JudgeInput& input);

}  // namespace grader
