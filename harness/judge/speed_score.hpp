// The score of a timed test (run/timed_comparison.hpp), once its outputs were checked: the ratio
// of the CPU time of the student's blocks to the reference's, the larger of the fastest block's
// (a busy machine only adds time, so the fastest of each is the least disturbed) and the usual
// block's (the mean of each program's blocks but its slowest tenth: code that is fast in a few
// blocks alone is timed by the others), full marks at or below the rubric's full_marks_at, none
// from zero_marks_at, linear between, rounded to 5 % so that a ratio that moves by its noise
// gives the same points run after run.
#pragma once

#include "verdict.hpp"

#include <functional>
#include <map>

namespace grader {

// `inputs` names what a block is made of ("lines"). Scores nothing when the student's program
// used the CPU while the reference's was timed (a thread or a signal handler at work).
Verdict score_speed(const std::vector<TimedBlock>& blocks, const SpeedBounds& bounds, const std::string& inputs);

// A test whose blocks are of several kinds, each timing a function of its own (normals: vertex_normals
// in some blocks, one_ring in the others, drawn from the block's seed): the ratio is that of the sum
// over the kinds of the student's fastest (and usual) block to the same sum of the reference's (one
// call of each function), and the output gives each kind's times and ratio, which `ratios` also
// receives.
using BlockKind = std::function<std::string(const TimedBlock&)>;
Verdict score_speed(const std::vector<TimedBlock>& blocks, const SpeedBounds& bounds, const std::string& inputs,
                    const BlockKind& kind_of, std::map<std::string, double>* ratios = nullptr);

// The first sampled output of the blocks that `check(block, input index, output)` finds wrong,
// as a message; nullopt when all are right.
using SampleCheck =
    std::function<std::optional<std::string>(const TimedBlock&, std::uint32_t, std::string_view)>;
std::optional<std::string> first_wrong_output(const std::vector<TimedBlock>& blocks, const SampleCheck& check);

}  // namespace grader
