#include "speed_score.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace grader {

namespace {

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    return values.empty() ? 0 : values[values.size() / 2];
}

// The CPU time a program uses while it waits for its next block: reading and writing a pipe.
constexpr double idle_allowance_seconds = 0.0001;

}  // namespace

std::optional<std::string> first_wrong_output(const std::vector<TimedBlock>& blocks, const SampleCheck& check)
{
    for (std::size_t k = 0; k < blocks.size(); ++k)
        for (auto const& [index, output] : blocks[k].sample)
            if (auto problem = check(blocks[k], index, output))
                return fmt::format("block {}, input {} of {}: {}", k + 1, index, blocks[k].count, *problem);
    return std::nullopt;
}

Verdict score_speed(const std::vector<TimedBlock>& blocks, const SpeedBounds& bounds, const std::string& inputs)
{
    if (blocks.empty())
        return {false, "no block was timed"};
    // a block during which the student's program used the CPU while it should have waited is not
    // compared: now and then the machine is to blame (it ran late); in many, the program is
    std::vector<double> yours, reference;
    double idle = 0;
    int disturbed = 0;
    for (TimedBlock const& block : blocks) {
        if (block.student_idle_seconds > idle_allowance_seconds + 0.02 * block.reference_seconds) {
            ++disturbed;
            idle = std::max(idle, block.student_idle_seconds);
            continue;
        }
        yours.push_back(block.student_seconds);
        reference.push_back(block.reference_seconds);
    }
    if (3 * disturbed > int(blocks.size()) || yours.empty())
        return {false, fmt::format("your program used up to {:.2f} ms of CPU time while the reference's block was timed, in "
                                   "{} blocks of {} (a thread, or a signal handler, at work?): the times cannot be "
                                   "compared, so the test scores nothing",
                                   1000 * idle, disturbed, blocks.size())};
    // each program's fastest block: a busy machine (another process on the same caches, a core
    // shared) only ever adds time, so the fastest of 21 is the least disturbed of each
    double const fastest_yours = *std::min_element(yours.begin(), yours.end());
    double const fastest_reference = *std::min_element(reference.begin(), reference.end());
    double const ratio = fastest_yours / std::max(fastest_reference, 1e-9);
    double const full = bounds.full_marks_at, zero = bounds.zero_marks_at;
    double const score = std::round(20 * (ratio <= full ? 1 : ratio >= zero ? 0 : (zero - ratio) / (zero - full))) / 20;
    std::string const output = fmt::format(
        "{} blocks of {} {} drawn as the test ran, yours and the reference's in two processes in turn: yours "
        "{:.2f} ms of CPU time in your fastest block ({:.2f} the median), the reference {:.2f} ms ({:.2f}); ratio "
        "{:.2f} (full marks up to {:g}, none from {:g})\n",
        blocks.size(), blocks.front().count, inputs, 1000 * fastest_yours, 1000 * median(yours),
        1000 * fastest_reference, 1000 * median(reference), ratio, full, zero);
    std::string const note =
        disturbed ? fmt::format("({} blocks were left out: your program used the CPU while the reference's ran)\n", disturbed) : "";
    Verdict verdict{score >= 1, output + note, score, std::nullopt};
    verdict.speed_ratio = ratio;
    return verdict;
}

}  // namespace grader
