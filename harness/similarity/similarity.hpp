// How much of their own code two submissions share, for one file of an exercise: sim's shares
// (sim_tester.hpp), less what the starter code (the stub every student has) already explains.
//
// For texts x and y, sim says which fraction of x's tokens are found in y, p(x, y), and in the
// stub, p(x, stub). x's own share with y is (p(x, y) - p(x, stub)) / (1 - p(x, stub)): what of
// x that is not the stub's is found in y. A pair's similarity is the larger of its two own shares
// (a copy padded with more code is still contained in the other). A text with fewer than
// `least_own_tokens` tokens of its own (an untouched stub, a stub with a line filled in) is
// compared with nothing: what little it has, any two students could write alike.
//
// Identical texts are compared once. A pair of which both are close to the reference solution is
// marked so: that is a leak of the reference, which `near_reference` lists on its own.
#pragma once

#include "similarity/sim_tester.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace grader {

struct HandedInText {
    std::string student;
    std::string text;
};

struct SimilarPair {
    std::string a, b;               // students, a < b
    double similarity = 0;          // the larger own share
    double a_in_b = 0, b_in_a = 0;  // each one's own share found in the other
    bool both_near_reference = false;  // a flagged pair of which both are close to the reference
};

struct NearReference {
    std::string student;
    double similarity = 0;
};

struct FileSimilarity {
    std::string exercise, file;     // "scanline", "scanline.cpp"
    std::size_t handed_in = 0;      // students with this file
    std::size_t distinct = 0;       // different texts among them
    std::size_t compared = 0;       // students with enough code of their own to compare
    std::vector<SimilarPair> pairs;             // every pair above 0, the most similar first
    std::vector<NearReference> near_reference;  // at or above the threshold, the closest first
    std::vector<std::string> too_large;         // students whose file was too large to compare (see below)
    std::vector<std::string> too_repetitive;    // and whose file repeats itself (compared_text.hpp): not compared
    std::string problem;            // sim could not run (then nothing else is known)
    // what was compared, for the report to show two texts side by side: the distinct texts, then the
    // stub and the reference (at `stub` and `reference`, or -1), each student's text, what sim found
    std::vector<std::string> texts;
    int stub = -1, reference = -1;
    std::map<std::string, int> text_of_student;
    SimPercentages sim;
};

inline constexpr int least_own_tokens = 48;  // twice sim's shortest run
// An exercise's file is a few KB (the solutions' 3 KB at most): larger ones are not compared, nor are
// those that repeat themselves (compared_text.hpp), so that nobody can make sim run for minutes
// and take the comparison of the others' files away.
inline constexpr std::size_t most_compared_bytes = 64 << 10;

struct SimilarityInput {
    std::string exercise, file;
    std::vector<HandedInText> handed_in;
    std::string stub;                      // the starter code ("" when there is none)
    std::optional<std::string> reference;  // the reference solution's, where this grader has it
    double threshold = 0.6;                // what near_reference and both_near_reference take
};

FileSimilarity compare_file(const SimilarityInput& input, const SimOptions& options);

}  // namespace grader
