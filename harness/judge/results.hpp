// What grading found: per test, per exercise, per submission. The judge fills the tests; the
// grade stage adds the build and run facts; the report stage only reads these.
#pragma once

#include "build/diagnostics.hpp"
#include "build/graphics_context.hpp"
#include "images/compare_images.hpp"
#include "rubric/rubric.hpp"

#include <optional>

#include <string>
#include <vector>

namespace grader {

// A test's outcome, and an exercise's: anything but a graded exercise scores 0 on every test.
enum class Status { passed, failed, error, timeout, crashed };
enum class ExerciseStatus { graded, missing, compile_error, link_error, harness_error };
const char* to_string(Status status);
const char* to_string(ExerciseStatus status);
std::optional<Status> status_named(const std::string& name);  // the inverse of to_string
std::optional<ExerciseStatus> exercise_status_named(const std::string& name);
bool did_not_build(ExerciseStatus status);  // compile_error, link_error, harness_error: its build log says why

// A render test's images and how they compare; the report stage writes the files and fills
// the paths.
struct RenderOutcome {
    ImageComparison comparison;  // holds the difference image
    Image student, reference;
    std::string student_path, reference_path, difference_path;
};

struct TestResult {
    std::string name;
    double score = 0;
    double max_score = 0;
    Status status = Status::failed;
    std::string output;  // what was tested and, on failure, the input, the expected and the obtained
    Visibility visibility = Visibility::visible;
    double seconds = 0;
    std::optional<RenderOutcome> render;
    std::optional<double> speed_ratio;  // a speed test that timed both: the student's time over the reference's
};


struct ExerciseResult {
    std::string name;
    std::string title;
    double score = 0;
    double max_score = 0;
    ExerciseStatus status = ExerciseStatus::graded;
    std::string message;
    std::vector<Diagnostic> diagnostics;
    std::string build_log;
    std::vector<std::string> reference_dependencies;  // whose references answered its calls
    std::vector<std::string> notes;                    // what the student should know about the build
    std::string program_output;                        // what the student's code printed
    int program_starts = 0;
    double build_seconds = 0;
    bool built_from_cache = false;  // its test program was the build cache's (build/build_cache.hpp)
    std::vector<std::string> objects_from_cache;  // the files whose objects were (its speed test's too)
    double run_seconds = 0;
    std::optional<GraphicsContext> graphics;
    std::vector<TestResult> tests;
    std::string input_key;  // what decided these results (grade/exercise_input_key.hpp)
    bool kept = false;      // taken from an earlier report, nothing run (grade --reuse)
    bool kept_from_the_class = false;  // and that report another grading's: the stubs as handed out,
                                       // graded once for a class (grade/stub_results.hpp)
};

struct Report {
    std::string source;  // the graded folder
    std::string rubric;  // the grader.json used
    std::string isolation;  // what confined the submission's processes
    std::vector<std::string> notes;  // said before the scores: what was taken from a loose submission
    std::string seed;                // what the seeded tests' cases were drawn from ("" for the public ones)
    double score = 0;
    double max_score = 0;
    double execution_time = 0;
    std::vector<ExerciseResult> exercises;
};

}  // namespace grader
