// `grader batch`: a class folder graded submission by submission, each by a `grader grade`
// child of its own (a grader that fails costs one student), several at once, in the sandbox
// when it works here; the timed tests take turns. Resumable: a submission whose files, rubric
// and grader have not changed since the last run in the same --out keeps its report; one graded
// again lists the points that moved and why.
//
// OUT/students/STUDENT/ holds submission/ (the files taken), taken.json, report.json, images/,
// grader.log and key.json (the fingerprints); OUT/ the summaries and the class report.
#pragma once

#include "batch/score_changes.hpp"
#include "batch/submissions.hpp"
#include "judge/results.hpp"
#include "rubric/rubric.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace grader {

struct BatchOptions {
    std::filesystem::path class_folder, out;
    std::filesystem::path grader_program;    // the `grader` that grades each submission
    std::filesystem::path toolchain_file;    // its toolchain.json
    std::vector<std::string> exercises;      // empty: all of the rubric's
    int jobs = 0;                            // submissions at once; 0: one per core
    std::string sandbox = "auto";            // grade's --sandbox
    double seconds_per_submission = 900;     // then its grader is stopped and the student marked failed
    bool regrade = false;                    // grade again even what has not changed
    std::filesystem::path build_cache;       // grade's --cache, shared by the class; empty: each grading its own
    bool no_build_cache = false;             // grade's --no-cache
    int build_cache_mb = 512;
    bool seed_per_student = false;           // grade --seed STUDENT: the seeded tests' cases drawn for each
    int shard = 1, shards = 1;               // grade only the shard-th of `shards` parts of the class: the
                                             // submissions at positions shard-1, shard-1+shards, ... in name order
};

struct StudentOutcome {
    SubmissionSource source;
    Taken taken;
    std::string state;    // "new", "submission changed", "rubric changed", "grader changed", "regraded", "unchanged",
                          // "points changed" (its stored report scored by the new points, nothing run)
    bool failed = false;  // its grader did not produce a report
    std::string error;    // then, why
    std::optional<Report> report;  // the grader's report (none when failed)
    std::vector<ScoreChange> changes;  // against the previous report, when there was one
    double seconds = 0;
};

struct BatchResult {
    std::vector<StudentOutcome> students;
    std::vector<std::string> ignored;  // entries of the class folder that are not submissions
    double seconds = 0;
    std::string shard = "1/1";         // which part of the class this is (grader merge puts them together)
    std::string reference_servers;     // how the references' runs under the seeds were started (a line), or ""
};

BatchResult grade_class(const Rubric& rubric, const BatchOptions& options);

}  // namespace grader
