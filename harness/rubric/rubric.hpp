// grader.json: the exercises, their tests, points, tolerances, limits and visibility.
// Validated when loaded: an unknown key, a wrong type, an unknown exercise or test, or an
// exercise without tests is a RubricError naming the key path.
#pragma once

#include "images/compare_images.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace grader {

struct RubricError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// What the test program of one exercise may use.
struct Limits {
    double time_s = 1;     // CPU seconds per test (and to load), all the program's threads together
    int memory_mb = 512;   // address space
    int output_kb = 64;    // what it may print, stdout and stderr together
    int scratch_mb = 64;   // what it may write to disk: its scratch folder, /tmp and /dev/shm together
};

enum class Visibility { visible, hidden, after_due_date, after_published };
const char* to_string(Visibility visibility);

// A speed test's score: the ratio of the medians of the student's blocks to the reference's
// (timed in the same run, interleaved), full marks at or below full_marks_at, none from
// zero_marks_at, linear between.
struct SpeedBounds {
    double full_marks_at = 2.0;
    double zero_marks_at = 6.0;
    // the CPU time a block may use, when less than the exercise's time_s (normals: 1 s, where its
    // renders need 10): a hopeless program, such as a quadratic one_ring, ends sooner
    std::optional<double> block_time_s;
};

struct RubricTest {
    std::string name;
    double points = 0;
    std::optional<double> tolerance;  // the judge's default when absent
    ImageTolerance image;             // for render tests
    SpeedBounds speed;                // for speed tests
    bool timed = false;               // a speed test: run alone, after the others (grade_submission)
    std::string description;
    Visibility visibility = Visibility::visible;
};

struct RubricExercise {
    std::string name;
    Limits limits;
    std::vector<RubricTest> tests;
    double max_score() const;
};

// grader.json's "similarity": what `grader batch` and `grader similarity` report.
struct SimilaritySettings {
    double report_above = 0.6;  // pairs sharing at least this much of their own code are flagged
};

struct Rubric {
    std::filesystem::path path;
    std::string course;  // grader.json's "course": the title of the class report
    SimilaritySettings similarity;
    std::vector<RubricExercise> exercises;
    const RubricExercise* find(const std::string& name) const;
    double max_score() const;
};

Rubric load_rubric(const std::filesystem::path& path);
Rubric parse_rubric(const std::string& text, const std::filesystem::path& path_for_messages);

}  // namespace grader
