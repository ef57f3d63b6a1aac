// What the grader's subcommands share: exit codes, usage errors, the toolchain's path, JSON
// files, temporary folders. Each family of subcommands is a file of this folder; main.cpp parses
// the command line (CLI11) and calls them.
#pragma once

#include "rubric/rubric.hpp"
#include "run/sandbox.hpp"
#include "similarity/class_similarity.hpp"
#include "toolchain/toolchain.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace grader::cli {

namespace fs = std::filesystem;

enum ExitCode { graded = 0, internal_error = 1, usage_error = 2 };

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

fs::path toolchain_path();  // $GRADER_TOOLCHAIN, or this build's toolchain.json
// --rubric's, or the repository's grader.json
Rubric load_rubric_or_default(const Toolchain& toolchain, const std::string& path);
// Throws a UsageError for a name of --exercise that the rubric does not have, with the names it has.
void check_exercise_names(const Rubric& rubric, const std::vector<std::string>& names);
void write_json(const fs::path& path, const nlohmann::ordered_json& j);

// Whether this build can draw inputs from a seed: the reference programs are there (not in a kit).
bool can_draw_inputs(const Toolchain& toolchain);

// Throws a UsageError when --cache's folder cannot be a build cache (a file; a folder of other files),
// or when the grading is unconfined (its students' code could change the cache).
void check_build_cache(const fs::path& folder, Isolation isolation);

// grader grade
struct GradeArguments {
    std::string source, submission, rubric, out = "grader-report", json_path = "<OUT>/report.json", gradescope, classroom,
        keep_work,
        color = "auto", sandbox = "off";
    std::vector<std::string> exercises, hidden;
    std::string timed_lock, program_lock, seed, turn_waits, reference_servers;
    std::string reuse;  // an earlier report.json of this submission: what did not change is kept
    std::string cache;  // the build cache's folder; empty: this grading's own
    bool no_cache = false;
    int cache_mb = 512;
    int jobs = 0;
    bool verbose = false, summary = false;
    bool none_handed_in_is_graded = false;  // grader batch: a student who handed in nothing scores 0
    std::string harness_key;                // grader batch: the harness's key, read once for the class
    bool sandbox_tried = false;             // grader batch: it has seen bubblewrap work here
};

int grade(const GradeArguments& args);

// grader batch, grader merge
struct BatchArguments {
    std::string class_folder, out, rubric, sandbox = "auto", seeds = "auto";
    std::vector<std::string> exercises;
    int jobs = 0;
    std::string shard;
    double timeout = 900;
    std::string cache;  // the build cache's folder; empty: OUT/.build-cache
    bool no_cache = false;
    int cache_mb = 512;
    bool regrade = false;
    bool similarity = true;  // then the similarity report too
};

int batch(const BatchArguments& args);
int merge(const std::vector<std::string>& shards, const std::string& out, const std::string& rubric_path);
// grader class-chart: OUT/speed.html again, from summary.json; pseudonymous to show the class
int class_chart(const std::string& graded, const std::string& page, bool anonymous);

// grader similarity; and the batch's similarity report (in OUT, `in_class_report`: linked to its index.html)
struct SimilarityArguments {
    std::string folder, out, rubric, sandbox = "auto";
    std::vector<std::string> exercises;
    std::optional<double> above;
};

int similarity(const SimilarityArguments& args);
ClassSimilarity similarity_of_class(const std::vector<StudentFolder>& submissions, const Rubric& rubric,
                                    const Toolchain& toolchain, const std::vector<std::string>& exercises,
                                    const fs::path& out, Isolation isolation, bool in_class_report);

// grader gradescope-package, grader release
int gradescope_package(const std::string& out, const std::string& rubric_path);
int release(const std::string& kit, const std::string& rubric_path);

// grader references, grader chart, grader list
int references(const std::string& out, const std::vector<std::string>& exercises);
struct ChartArguments {
    std::string source, out = "grader-charts";
    std::vector<std::string> families;
};

int chart(const ChartArguments& args);
int list(const std::string& rubric_path);

}  // namespace grader::cli
