// A student's entry in a batch's summary.json, both ways: what `grader batch` writes, and what
// `grader merge` reads back from each shard (strictly: files/strict_json.hpp). The report itself
// is the student's report.json (report/report_json.hpp).
#pragma once

#include "batch/grade_class.hpp"
#include "files/strict_json.hpp"

#include <nlohmann/json.hpp>

namespace grader {

nlohmann::ordered_json student_outcome_json(const StudentOutcome& student);  // without the report
StudentOutcome student_outcome_from(const StrictJson& entry);                // its report left empty

}  // namespace grader
