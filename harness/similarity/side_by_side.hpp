// Two texts of a file's comparison side by side, the passages they share marked: each run of tokens
// sim found in both a colour of its own on both sides, with the lines it matches on the other; the
// lines that are the starter code's grey, whichever text they are in. What a page of the similarity
// report shows; from what the comparison kept, without running sim again.
#pragma once

#include "similarity/similarity.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace grader {

struct SideBySideText {
    int text = -1;     // an index into FileSimilarity::texts
    std::string name;  // who wrote it ("alice", "the reference solution")
};

// The view of similarity_pair.html.mustache's two columns: {"columns": [left, right], "shared_runs": N}.
nlohmann::json side_by_side(const FileSimilarity& file, const SideBySideText& left, const SideBySideText& right);

}  // namespace grader
