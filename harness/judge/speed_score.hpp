// The score of a timed test (run/timed_comparison.hpp), once its outputs were checked: the ratio
// of the CPU time of the student's fastest block to the reference's fastest (a busy machine only
// adds time, so the fastest of each is the least disturbed), full marks at or below the rubric's
// full_marks_at, none from zero_marks_at, linear between, rounded to 5 % so that a ratio that
// moves by its noise gives the same points run after run.
#pragma once

#include "verdict.hpp"

namespace grader {

// `inputs` names what a block is made of ("lines"). Scores nothing when the student's program
// used the CPU while the reference's was timed (a thread or a signal handler at work).
Verdict score_speed(const std::vector<TimedBlock>& blocks, const SpeedBounds& bounds, const std::string& inputs);

// The first sampled output of the blocks that `check(block, input index, output)` finds wrong,
// as a message; nullopt when all are right.
using SampleCheck =
    std::function<std::optional<std::string>(const TimedBlock&, std::uint32_t, std::string_view)>;
std::optional<std::string> first_wrong_output(const std::vector<TimedBlock>& blocks, const SampleCheck& check);

}  // namespace grader
