// Stage 3 of the flow: the trusted parent turns what the test program observed into scores.
// Nothing the program printed or wrote counts: only its values, compared with the reference
// solution's values on the same cases (or checked for the contract's properties).
#pragma once

#include "catalog/catalog.hpp"
#include "judge/results.hpp"
#include "observation/observation_stream.hpp"
#include "rubric/rubric.hpp"
#include "run/run_test_program.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace grader {

using ReferenceObservations = std::map<std::string, TestObservations>;

// What the reference solution gave, as its test program wrote it when the harness was built.
// Throws std::runtime_error when the file is missing.
ReferenceObservations load_reference_observations(const std::filesystem::path& path);

std::vector<TestResult> judge_exercise(const ExerciseSpec& exercise, const RubricExercise& rubric,
                                       const ProgramRun& run, const ReferenceObservations& reference);

// Whether a timed test's block holds a wrong output, as the exercise's judge finds it given that
// block alone: it scores no ratio, since speed counts only for right answers (or it cannot read
// the outputs). The block's idle time is left out: a busy machine's doing, never a wrong answer.
bool timed_block_is_wrong(const ExerciseSpec& exercise, const RubricTest& test, const TimedBlock& block);

// Whether a timed test's blocks so far, their answers right (each block's were checked as it
// came), give a ratio at or below this share of the rubric's full_marks_at: full marks that more
// blocks would not take away (the reference's code measures 0.97 to 1.27 against a bound of 2).
inline constexpr double settled_share_of_full_marks = 0.75;
bool timed_blocks_earn_full_marks(const ExerciseSpec& exercise, const RubricTest& test,
                                  const std::vector<TimedBlock>& blocks);
// Whether every block so far took at least this multiple of the rubric's zero_marks_at times the
// reference's block of its round (9 for a bound of 6): no marks, which more blocks would not give
// (a ninefold slower program's blocks are ninefold dearer, 21 of them a second or more for
// nothing). Every block, not their ratio: with 8 blocks none is left out as the slowest tenth, and
// one slow block (a busy machine's moment, an input the code is slow on) would make the ratio of
// a program that is as fast as the reference everywhere else (red team 44). Then the judge's ratio
// is at least that multiple too (its fastest blocks' is).
inline constexpr double settled_multiple_of_no_marks = 1.5;
bool timed_blocks_earn_no_marks(const RubricTest& test, const std::vector<TimedBlock>& blocks);

}  // namespace grader
