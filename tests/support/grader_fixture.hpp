// What the end-to-end tests share: running the real `grader` command on a folder and reading
// its JSON report, and making submissions out of solutions/ with one file replaced or mutated.
#pragma once

#include "run/sandbox.hpp"
#include "toolchain/toolchain.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>

#include <filesystem>
#include <string>
#include <vector>

namespace grader::testing {

namespace fs = std::filesystem;

fs::path repository();   // the checkout: grader.json, exercises/, solutions/, tests/
fs::path grader_path();  // the built grader command

struct GraderRun {
    int exit_code = -1;
    std::string output;  // stdout and stderr
    nlohmann::json report;  // the JSON report, when one was written
    double seconds = 0;
};
// `grade` gets --json to a temporary file; environment: "NAME=value" for the grader
GraderRun run_grader(const std::vector<std::string>& arguments, const std::vector<std::string>& environment = {});
GraderRun grade(const fs::path& source, const std::vector<std::string>& exercises = {},
                const std::vector<std::string>& options = {});  // more of grade's options

// The build's toolchain.json: where its programs, libraries and reference files are.
Toolchain const& toolchain();

// A fresh, empty folder under the temporary folder, its name ending in tag.
fs::path fresh_folder(const std::string& tag);
// A fresh folder holding a copy of solutions/.
fs::path copy_of_solutions();
// Each exercise's own tests, harness/exercises/NAME/tests/: its calibration, its alternative.
std::vector<fs::path> exercise_test_folders();
// A submission made of every exercise's alternative (harness/exercises/NAME/tests/alternative/: a
// correct solution written differently from solutions/), made once per test program.
fs::path alternatives();

// source with each `find` (which must occur exactly once) replaced: a known-wrong variant.
struct Replacement {
    std::string find, replace;
};
std::string mutate(const std::string& source, const std::vector<Replacement>& replacements);

// A copy of solutions/ with an entry of the exercise's calibration (harness/exercises/NAME/tests/
// calibration.json: `list` is "slow" or "known_wrong", `name` the entry's) applied to its file.
fs::path calibration_variant(const std::string& exercise, const std::string& list, const std::string& name);
// A rubric of grader.json's exercise with that one test alone, in a fresh folder: its path.
fs::path rubric_of_one_test(const std::string& exercise, const std::string& test);
// That test's result for the submission `source`, graded with such a rubric.
nlohmann::json graded_alone(const fs::path& source, const std::string& exercise, const std::string& test,
                            const fs::path& rubric);
// A fresh copy of the stubs (exercises/), a comment added to every file handed in: under a seed
// their cases are drawn (the untouched stubs are graded on the public cases).
fs::path started_stubs();
// Whether a timed test's output says its blocks were all timed (21), or stopped at the 8th with
// full marks to spare, or with no marks to spare: neither stopped by a wrong answer nor as hopeless.
enum class TimedRounds { all, settled, settled_without_marks, other };
TimedRounds timed_rounds(const std::string& output);

// The report of grading one exercise of solutions/ with those replacements in its file (or in
// `file`, relative to the submission), with more of grade's options.
nlohmann::json grade_mutant(const std::string& exercise, const std::vector<Replacement>& replacements,
                            const std::string& file = "", const std::vector<std::string>& options = {});

// A script or program of the repository (deploy/...) run as its users would: the minimal
// environment plus `environment`, in `folder` when given; its output capped at 4 MiB.
struct ScriptRun {
    bool succeeded = false;
    std::string output;
};
ScriptRun run_script(const std::vector<std::string>& argv, const std::vector<std::string>& environment, double seconds,
                     const fs::path& folder = {});

std::string read_file(const fs::path& path);
void write_file(const fs::path& path, const std::string& text);
std::size_t count_of(const std::string& text, const std::string& part);  // its occurrences, apart

const nlohmann::json& exercise_of(const nlohmann::json& report, const std::string& name);
const nlohmann::json& test_of(const nlohmann::json& report, const std::string& exercise, const std::string& test);

}  // namespace grader::testing

// For a test that needs bubblewrap to confine: where it cannot (a chroot, user namespaces off) the
// test skips, saying why, unless GRADER_REQUIRE_SANDBOX is set (CI sets it): then it fails.
#define GRADER_NEEDS_SANDBOX()                                                                          \
    do {                                                                                                \
        if (!::grader::bubblewrap_problem().empty()) {                                                  \
            if (std::getenv("GRADER_REQUIRE_SANDBOX"))                                                  \
                FAIL() << "GRADER_REQUIRE_SANDBOX: " << ::grader::bubblewrap_problem();                   \
            GTEST_SKIP() << "needs the sandbox: " << ::grader::bubblewrap_problem();                      \
        }                                                                                               \
    } while (false)
