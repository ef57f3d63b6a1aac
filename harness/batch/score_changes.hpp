// What moved between a student's previous report and the new one, test by test, and why: the
// rubric's points for the test, the test added or removed, or its outcome (the submission, the
// grader, or a tolerance changed).
#pragma once

#include "judge/results.hpp"

#include <string>
#include <vector>

namespace grader {

struct ScoreChange {
    std::string exercise, test;  // test empty: the exercise as a whole (added or removed)
    double before = 0, after = 0;
    std::string why;
};

std::vector<ScoreChange> score_changes(const Report& before, const Report& after);
std::string describe(const ScoreChange& change);  // "phong.specular: 2 -> 3 (the rubric gives it 3 points, was 2)"

}  // namespace grader
