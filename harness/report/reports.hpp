// Stage 4 of the flow: the report, written for people and for other tools.
//   json_report        the grader's own format (docs/report-formats.md)
//   gradescope_report  Gradescope's results.json: tests flattened, named EXERCISE.TEST
//   print_terminal_report  a summary per exercise and per failed test
#pragma once

#include "judge/results.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace grader {

nlohmann::ordered_json json_report(const Report& report);
nlohmann::ordered_json gradescope_report(const Report& report);

struct TerminalStyle {
    bool color = false;
    bool verbose = false;  // also passed tests and build warnings
};
void print_exercise_line(std::FILE* out, const ExerciseResult& exercise, const TerminalStyle& style);
void print_terminal_report(std::FILE* out, const Report& report, const TerminalStyle& style);

}  // namespace grader
