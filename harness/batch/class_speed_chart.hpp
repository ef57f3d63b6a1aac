// The class's "speed against accuracy" page (OUT/speed.html), from summary.json alone: for each
// speed test of the rubric, each student a point, their accuracy in the exercise (its score less
// its speed tests', as a share of the rest) against their speed ratio (their time over the
// reference's, log scale), the reference marked at (1, 100 %), the rubric's bounds drawn, so that
// who is right and slow, fast and wrong, or both right and fast shows at a glance. A student whose
// speed was not timed (their code failed, timed out, or was wrong) sits in a column of its own.
// Pseudonymous (`anonymous`): students numbered in an order drawn anew each time, no names, no links:
// for showing the class.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace grader {

// Throws std::runtime_error naming the key of a summary.json it cannot read.
std::string class_speed_page(const nlohmann::json& summary, bool anonymous);

// Writes `page` (default OUT/speed.html) from OUT/summary.json; returns how many speed tests it charts.
int write_class_speed_page(const std::filesystem::path& graded, const std::filesystem::path& page, bool anonymous);

}  // namespace grader
