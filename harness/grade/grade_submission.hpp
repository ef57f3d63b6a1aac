// The whole flow for one submission: for each exercise, in parallel, build -> run -> judge.
// A failure in one exercise (missing file, compile error, crash, hang) scores that exercise
// alone; the others are graded as if it were not there.
#pragma once

#include "catalog/catalog.hpp"
#include "judge/results.hpp"
#include "rubric/rubric.hpp"
#include "run/sandbox.hpp"
#include "toolchain/toolchain.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace grader {

struct GradeOptions {
    std::filesystem::path source_dir;
    std::vector<std::string> exercises;     // empty: every exercise of the rubric
    int jobs = 0;                           // exercises built and run at once; 0: one per core
    std::filesystem::path keep_work_dir;    // empty: a temporary folder, removed afterwards
    std::function<void(const ExerciseResult&)> on_exercise_graded;  // called as each is judged, in order
    Isolation isolation = Isolation::none;  // how the submission's compiler and test programs are confined
    std::vector<std::filesystem::path> also_hidden;  // folders no confined process may see (a class, its reports)
    std::filesystem::path timed_lock;       // when set, the timed tests wait for this file's lock: graders
                                            // running side by side time one at a time
    std::filesystem::path program_lock;     // when set, shared with the graders beside it: a dependent's test
                                            // program runs alone among all of theirs (grade/program_turns.hpp)
    std::filesystem::path turn_waits;       // when set, the seconds this grader waited for turns (grader batch's)
    std::string seed;                       // draws the seeded tests' extra cases (cases/seed.hpp); "" for
                                            // the build's, seed 0. Needs the reference programs.
    // An earlier report of this submission (grade --reuse): an exercise whose input key is its
    // report's there (grade/exercise_input_key.hpp) keeps its results, nothing run, unless the
    // harness failed in it. Its images are the caller's to bring along.
    std::optional<Report> previous;
    // Where the compiled objects and test programs are shared by content (build/build_cache.hpp):
    // empty, a folder of this grading's own, removed with it; bounded by build_cache_bytes.
    std::filesystem::path build_cache;
    bool no_build_cache = false;            // compile every file, keep nothing
    std::uintmax_t build_cache_bytes = std::uintmax_t(512) << 20;
    // grader batch's servers of the references' runs under the seeds (batch/reference_servers.hpp):
    // a folder of sockets, one an exercise that renders; empty: every run a program of its own
    std::filesystem::path reference_servers;
    // the harness's key (harness_key), as grader batch read it once for the class; empty: read here
    std::string harness_key;
};

Report grade_submission(const Toolchain& toolchain, const Rubric& rubric, const GradeOptions& options);

// The seed an exercise's drawn cases come from: the student's text (their name, their e-mail), the
// exercise and the files handed in for it, so that answers copied from one report into the next
// submission meet other cases, and an exercise whose files did not change draws what it drew (its
// results can be kept: --reuse); and the reference solutions, which only the instructor's checkout
// and the Gradescope package have, so that nobody can draw a submission's cases or scenes
// beforehand with the kit's code and change a comment until the draw suits them (red team 14: a
// scene near one whose image they hold). 0 (the public cases) for an empty student; without
// solutions/ (a kit), the name and files alone.
std::uint64_t drawing_seed(const std::string& student, const ExerciseSpec& exercise,
                           const std::filesystem::path& source_dir, const std::filesystem::path& solutions);

// Whether every file of the exercise in `source_dir` is byte for byte the stub handed out (the
// grader's exercises/): such an exercise is graded on the public cases under any seed. The seed's
// cases guard against answers written for the public ones, and these files hold nothing of the
// student's (its result is then the same for every student, and the reference is not run again).
bool handed_out_untouched(const ExerciseSpec& exercise, const std::filesystem::path& source_dir,
                          const std::filesystem::path& stubs);

}  // namespace grader
