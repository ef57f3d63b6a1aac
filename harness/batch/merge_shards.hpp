// `grader merge`: the outputs of `grader batch --shard i/N` (one per machine, or per Slurm array
// task) put back together as if one batch had graded the class: the student folders copied into
// one --out, then the summaries and the class report written from them.
#pragma once

#include "batch/grade_class.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace grader {

struct MergeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Reads each shard's summary.json and students/; copies the students into out/students/ (their
// report's image paths rewritten). A MergeError names the shard and what is wrong: no
// summary.json, shards of different counts or rubrics, a shard missing or given twice, a
// student graded by two shards.
BatchResult merge_shards(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out);

}  // namespace grader
