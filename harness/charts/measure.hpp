// Runs a measurement pseudo-test (measure_*) of an exercise's test program twice, for the
// reference solution and for the graded source, each in its own child process with limits.
// The student's program is built as for grading, once per exercise, but with the student's own
// files for the exercises it builds on (no calls to the references' process); it also gets the reference's
// shaders (--compare-shaders), so that a GLSL method's cost is timed beside the reference's, in
// one process, frames interleaved.
#pragma once

#include "build/build_test_program.hpp"
#include "observation/observation_stream.hpp"
#include "toolchain/toolchain.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace grader {

struct Measurement {
    std::optional<TestObservations> reference, student;
    std::string reference_problem, student_problem;  // why one is missing
};

class Measurer {
public:
    Measurer(const Toolchain& toolchain, std::filesystem::path source_dir, std::filesystem::path work_dir);
    Measurement measure(const std::string& exercise, const std::string& pseudo_test);

private:
    const BuildResult& student_program(const std::string& exercise);
    const Toolchain& toolchain_;
    std::filesystem::path source_dir_, work_dir_;
    std::map<std::string, BuildResult> built_;
};

}  // namespace grader
