#include "judge_exercise.hpp"

#include "files/whole_file.hpp"
#include "judge/verdict.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace grader {

namespace {

Status status_of(TestRun::Outcome outcome)
{
    switch (outcome) {
    case TestRun::Outcome::completed: return Status::passed;
    case TestRun::Outcome::error: return Status::error;
    case TestRun::Outcome::crashed: return Status::crashed;
    case TestRun::Outcome::timeout: return Status::timeout;
    }
    return Status::error;
}

}  // namespace

ReferenceObservations load_reference_observations(const std::filesystem::path& path)
{
    std::optional<std::string> const text = read_whole_file(path);
    if (!text)
        throw std::runtime_error(path.string() + ": the reference observations are missing; rebuild the harness");
    ObservationReader reader;
    reader.feed(*text);
    reader.finish();
    return reader.tests();
}

std::vector<TestResult> judge_exercise(const ExerciseSpec& exercise, const RubricExercise& rubric,
                                       const ProgramRun& run, const ReferenceObservations& reference)
{
    std::vector<TestResult> results;
    for (RubricTest const& test : rubric.tests) {
        TestResult result;
        result.name = test.name;
        result.max_score = test.points;
        result.visibility = test.visibility;

        auto const observed = run.tests.find(test.name);
        auto const expected = reference.find(test.name);
        if (observed == run.tests.end()) {
            result.status = Status::error;
            result.output = "the test did not run";
        } else if (observed->second.outcome != TestRun::Outcome::completed) {
            result.status = status_of(observed->second.outcome);
            result.output = observed->second.reason;
            result.seconds = observed->second.seconds;
            if (test.timed && observed->second.unfinished && exercise.unfinished_block)
                result.output += "\n" + exercise.unfinished_block(test.name, *observed->second.unfinished);
        } else if (expected == reference.end() || !expected->second.ended || !expected->second.error.empty()) {
            result.status = Status::error;
            result.output = expected != reference.end() && !expected->second.error.empty()
                                ? "no reference: " + expected->second.error
                                : "the reference solution has no observation for this test: rebuild the harness";
        } else {
            JudgeInput const input{test.name,  observed->second.observations.values, expected->second.values, test.tolerance,
                                   test.image, test.speed, &observed->second.blocks};
            result.seconds = observed->second.seconds;
            std::vector<TimedBlock> const& blocks = observed->second.blocks;
            std::string settled;
            if (observed->second.settled_early && !timed_blocks_earn_no_marks(test, blocks))
                settled = fmt::format("(timing stopped after {} blocks: a ratio of at most {:g} ({:g} x full marks' "
                                      "{:g}) is full marks that more blocks would not change)\n",
                                      blocks.size(), settled_share_of_full_marks * test.speed.full_marks_at,
                                      settled_share_of_full_marks, test.speed.full_marks_at);
            else if (observed->second.settled_early)
                settled = fmt::format("(timing stopped after {} blocks: each of them at least {:g} ({:g} x no marks' "
                                      "{:g}) times the reference's is no marks, which more blocks would not change)\n",
                                      blocks.size(), settled_multiple_of_no_marks * test.speed.zero_marks_at,
                                      settled_multiple_of_no_marks, test.speed.zero_marks_at);
            try {
                Verdict verdict = exercise.judge(input);
                result.status = verdict.passed ? Status::passed : Status::failed;
                result.score = test.points * verdict.fraction.value_or(verdict.passed ? 1.0 : 0.0);
                result.output = verdict.output + settled;
                result.render = std::move(verdict.render);
                result.speed_ratio = verdict.speed_ratio;
            } catch (std::exception const& e) {
                // what the student's program wrote has a shape no judge reads (a mesh without its
                // positions, an object for a number): its test's error, not the grader's
                if (!dynamic_cast<nlohmann::json::exception const*>(&e) && !dynamic_cast<std::logic_error const*>(&e))
                    throw;
                result.status = Status::error;
                result.output = std::string("the test program wrote values of a shape this test does not read: ") + e.what();
            }
        }
        results.push_back(result);
    }
    return results;
}

namespace {

// The ratio the exercise's judge gives a timed test's blocks alone; none where it finds an output
// wrong or cannot read one.
std::optional<double> ratio_of(const ExerciseSpec& exercise, const RubricTest& test, const std::vector<TimedBlock>& blocks)
{
    Values const none;
    JudgeInput const input{test.name, none, none, test.tolerance, test.image, test.speed, &blocks};
    try {
        return exercise.judge(input).speed_ratio;
    } catch (nlohmann::json::exception const&) {
        return std::nullopt;
    } catch (std::logic_error const&) {
        return std::nullopt;
    }
}

}  // namespace

bool timed_block_is_wrong(const ExerciseSpec& exercise, const RubricTest& test, const TimedBlock& block)
{
    std::vector<TimedBlock> alone{block};
    alone.front().student_idle_seconds = 0;
    return !ratio_of(exercise, test, alone);
}

namespace {

// The ratio of the blocks' times alone, without their samples: at no cost of checking them again.
std::optional<double> ratio_of_times(const ExerciseSpec& exercise, const RubricTest& test,
                                     const std::vector<TimedBlock>& blocks)
{
    std::vector<TimedBlock> times;
    times.reserve(blocks.size());
    for (TimedBlock const& block : blocks) {
        TimedBlock& copy = times.emplace_back();
        copy.seed = block.seed;
        copy.count = block.count;
        copy.student_seconds = block.student_seconds;
        copy.reference_seconds = block.reference_seconds;
        copy.student_idle_seconds = block.student_idle_seconds;
    }
    return ratio_of(exercise, test, times);
}

}  // namespace

bool timed_blocks_earn_full_marks(const ExerciseSpec& exercise, const RubricTest& test,
                                  const std::vector<TimedBlock>& blocks)
{
    std::optional<double> const ratio = ratio_of_times(exercise, test, blocks);
    return ratio && *ratio <= settled_share_of_full_marks * test.speed.full_marks_at;
}

bool timed_blocks_earn_no_marks(const RubricTest& test, const std::vector<TimedBlock>& blocks)
{
    double const multiple = settled_multiple_of_no_marks * test.speed.zero_marks_at;
    return !blocks.empty() && std::all_of(blocks.begin(), blocks.end(), [&](const TimedBlock& block) {
        return block.reference_seconds > 0 && block.student_seconds >= multiple * block.reference_seconds;
    });
}

}  // namespace grader
