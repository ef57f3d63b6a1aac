// What the reference's program answers, for the tests that look at answers themselves rather
// than at a grading: under a seed, or on the public cases.
#pragma once

#include "judge/judge_exercise.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace grader::testing {

// Every test but the timed ones, under a seed ("": the public cases).
ReferenceObservations reference_answers(const std::string& exercise, const std::string& seed);

// Whether two answers differ by more than a judge's tolerance would forgive (1e-3, relative).
bool differ(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace grader::testing
