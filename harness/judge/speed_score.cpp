#include "speed_score.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace grader {

namespace {

// The CPU time a program uses while it waits for its next block: reading and writing a pipe.
constexpr double idle_allowance_seconds = 0.0001;

// A program's usual block: the mean of its blocks but the slowest tenth, where what a busy machine
// adds now and then lands. Against a program whose code is fast in a few blocks alone, chosen by
// what it was given (a height_scale, a quarter turn: red team 24, full marks at 11 times the
// reference's time by the fastest blocks), the fastest block is no measure: the usual one is.
double usual(std::vector<double> times)
{
    std::sort(times.begin(), times.end());
    std::size_t const kept = times.size() - times.size() / 10;
    double sum = 0;
    for (std::size_t k = 0; k < kept; ++k)
        sum += times[k];
    return kept == 0 ? 0 : sum / double(kept);
}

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
    return score_speed(blocks, bounds, inputs, nullptr);
}

Verdict score_speed(const std::vector<TimedBlock>& blocks, const SpeedBounds& bounds, const std::string& inputs,
                    const BlockKind& kind_of, std::map<std::string, double>* ratios)
{
    if (blocks.empty())
        return {false, "no block was timed\n"};
    // a block during which the student's program used the CPU while it should have waited is not
    // compared: now and then the machine is to blame (it ran late); in many, the program is
    struct Times {
        std::vector<double> yours, reference;
    };
    std::map<std::string, Times> kinds;  // one kind, "", without kind_of
    double idle = 0;
    int disturbed = 0;
    for (TimedBlock const& block : blocks) {
        Times& times = kinds[kind_of ? kind_of(block) : ""];
        if (block.student_idle_seconds > idle_allowance_seconds + 0.02 * block.reference_seconds) {
            ++disturbed;
            idle = std::max(idle, block.student_idle_seconds);
            continue;
        }
        times.yours.push_back(block.student_seconds);
        times.reference.push_back(block.reference_seconds);
    }
    bool const a_kind_left_out =
        std::any_of(kinds.begin(), kinds.end(), [](const auto& kind) { return kind.second.yours.empty(); });
    if (3 * disturbed > int(blocks.size()) || a_kind_left_out)
        return {false, fmt::format("your program used up to {:.2f} ms of CPU time while the reference's block was timed, in "
                                   "{} blocks of {} (a thread, or a signal handler, at work?): the times cannot be "
                                   "compared, so the test scores nothing\n",
                                   1000 * idle, disturbed, blocks.size())};
    // each program's fastest block (of each kind): a busy machine (another process on the same
    // caches, a core shared) only ever adds time, so the fastest of 21 is the least disturbed of
    // each; and each program's usual block (usual()), so that the code of most blocks counts. The
    // ratio is the larger of the two.
    double fastest_yours = 0, fastest_reference = 0, usual_yours = 0, usual_reference = 0;
    std::string per_kind;
    bool some_left_out = false;  // a tenth of fewer than 10 blocks is none (a test settled at its 8th)
    for (auto const& [kind, times] : kinds) {
        some_left_out = some_left_out || times.yours.size() >= 10;
        double const yours = *std::min_element(times.yours.begin(), times.yours.end());
        double const reference = *std::min_element(times.reference.begin(), times.reference.end());
        double const yours_usually = usual(times.yours), reference_usually = usual(times.reference);
        fastest_yours += yours;
        fastest_reference += reference;
        usual_yours += yours_usually;
        usual_reference += reference_usually;
        double const kind_ratio =
            std::max(yours / std::max(reference, 1e-9), yours_usually / std::max(reference_usually, 1e-9));
        if (ratios)
            (*ratios)[kind] = kind_ratio;
        if (!kind.empty())
            per_kind += fmt::format("  {}: yours {:.2f} ms of CPU time in your fastest of {} blocks ({:.2f} usually), "
                                    "the reference {:.2f} ms ({:.2f}); ratio {:.2f}\n",
                                    kind, 1000 * yours, times.yours.size(), 1000 * yours_usually, 1000 * reference,
                                    1000 * reference_usually, kind_ratio);
    }
    double const fastest_ratio = fastest_yours / std::max(fastest_reference, 1e-9),
                 usual_ratio = usual_yours / std::max(usual_reference, 1e-9);
    double const ratio = std::max(fastest_ratio, usual_ratio);
    double const full = bounds.full_marks_at, zero = bounds.zero_marks_at;
    double const score = std::round(20 * (ratio <= full ? 1 : ratio >= zero ? 0 : (zero - ratio) / (zero - full))) / 20;
    std::string const which = fmt::format("the larger of the fastest blocks' {:.2f} and the usual blocks' {:.2f} (the mean "
                                          "of each program's blocks{})",
                                          fastest_ratio, usual_ratio, some_left_out ? " but its slowest tenth" : "");
    std::string output;
    if (per_kind.empty()) {
        output = fmt::format(
            "{} blocks of {} {} drawn as the test ran, yours and the reference's in two processes in turn: yours "
            "{:.2f} ms of CPU time in your fastest block ({:.2f} usually), the reference {:.2f} ms ({:.2f}); ratio "
            "{:.2f}, {} (full marks up to {:g}, none from {:g})\n",
            blocks.size(), blocks.front().count, inputs, 1000 * fastest_yours, 1000 * usual_yours,
            1000 * fastest_reference, 1000 * usual_reference, ratio, which, full, zero);
    } else {
        output = fmt::format("{} blocks of {} {} drawn as the test ran, yours and the reference's in two processes in "
                             "turn, each block timing one function:\n{}together ratio {:.2f}, {}, each the sum over the "
                             "functions (full marks up to {:g}, none from {:g})\n",
                             blocks.size(), blocks.front().count, inputs, per_kind, ratio, which, full, zero);
    }
    std::string const note =
        disturbed ? fmt::format("({} blocks were left out: your program used the CPU while the reference's ran)\n", disturbed) : "";
    Verdict verdict{score >= 1, output + note, score, std::nullopt};
    verdict.speed_ratio = ratio;
    return verdict;
}

}  // namespace grader
