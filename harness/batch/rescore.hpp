// A change of points only: the batch scores the stored reports again, running nothing.
//   rubric_run_key  what of grader.json the grading runs by: everything but the tests' points,
//                   the descriptions, the visibility and the course's title, in the file's
//                   order (the tests run in it). Two rubrics with the same key give every test
//                   the same outcome and fraction.
//   rescore         a stored report scored by another rubric of the same key: each test keeps
//                   its fraction of its points (score / max_score), under its new points and
//                   visibility; none when that fraction was not kept (a test that had no points
//                   and now has some) or the report's tests are not the rubric's.
#pragma once

#include "judge/results.hpp"
#include "rubric/rubric.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace grader {

std::string rubric_run_key(const std::filesystem::path& rubric_file);
std::optional<Report> rescore(const Report& stored, const Rubric& rubric);

}  // namespace grader
