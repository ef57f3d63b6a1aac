// Debian's similarity-tester (Dick Grune's `sim`: sim_c++ for C++, sim_c for GLSL, which is C's
// syntax), run confined as the compiler is: it reads students' files. Its tokens make layout,
// comments, identifiers and the values of literals alike, so a copy with names renamed and
// comments changed reads as the same text. The files are given to it under names of ours
// (f0.cpp, f1.cpp, ...), never a student's.
#pragma once

#include "run/sandbox.hpp"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace grader {

enum class SimLanguage { cpp, c };  // sim_c++, or sim_c (GLSL)
SimLanguage sim_language_of(const std::string& file);  // by the extension: .glsl is C

// Why sim cannot run here ("sim_c++ is not installed: apt-get install similarity-tester"), or
// nullopt when it can.
std::optional<std::string> sim_missing(SimLanguage language);

// A run of tokens that two texts share: lines first..last of each (1-based, both included).
struct SimRun {
    int a = 0, a_first = 0, a_last = 0;
    int b = 0, b_first = 0, b_last = 0;
    int tokens = 0;
};

// What sim found in a set of texts, each compared to each other on its own (-e).
struct SimPercentages {
    std::vector<int> tokens;                         // each text's significant tokens
    std::map<std::pair<int, int>, double> share;     // (i, j): the fraction of i's tokens also found in j
    std::map<std::pair<int, int>, std::vector<SimRun>> runs;  // (i, j), i < j: the runs they share
    double of(int i, int j) const;                   // 0 where sim found nothing
    const std::vector<SimRun>& runs_of(int i, int j) const;  // either order
};

struct SimOptions {
    Isolation isolation = Isolation::none;
    double wall_seconds = 120;  // then sim is stopped
};

// Throws std::runtime_error saying what went wrong (sim missing, stopped, its output unreadable).
SimPercentages sim_percentages(SimLanguage language, const std::vector<std::string>& texts, const SimOptions& options);

}  // namespace grader
