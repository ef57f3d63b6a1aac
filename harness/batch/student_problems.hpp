// What went wrong with a student's submission other than wrong answers, said where an instructor
// looks (the class table, summary.csv and summary.json, the batch's last lines): it was not
// graded, its archive could not be read, an exercise does not compile or link, a test timed out
// or crashed, files are missing, files were skipped.
#pragma once

#include "batch/grade_class.hpp"

#include <string>
#include <vector>

namespace grader {

struct StudentProblem {
    std::string kind;                 // "does not compile", "timed out", ... (problem_kinds())
    std::vector<std::string> where;   // the exercises, tests or files it concerns, or why
    std::vector<std::string> exercises;  // the exercises among them (a test's, a file's)
    std::string text() const;         // "does not compile: scanline, phong"
};

// The kinds, in the order they are listed: the worst first.
const std::vector<std::string>& problem_kinds();

std::vector<StudentProblem> problems_of(const StudentOutcome& student);
std::string problems_text(const std::vector<StudentProblem>& problems);  // "does not compile: scanline; timed out: bresenham.speed"

// Whether nothing of the submission could be graded: no report, or an archive that cannot be read.
bool not_graded(const StudentOutcome& student);

}  // namespace grader
