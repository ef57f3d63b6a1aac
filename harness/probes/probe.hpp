// A test program runs the tests of one exercise against the code it is linked with (a
// submission's, or the reference solution) and writes what it observed (observation_stream.hpp).
// It judges nothing, and times nothing. probe_main.cpp is its main; each exercise's probe file defines run_test.
#pragma once

#include "observation/observation_stream.hpp"
#include "observation/timed_protocol.hpp"

#include <string>
#include <vector>

namespace grader::probe {

// Calls the exercise's functions on the test's cases and writes one value per case.
void run_test(const std::string& test, ObservationWriter& out);

// A timed test (--timed TEST): answers the grader's commands until it says stop. The exercises
// without one have the default, which has none (probe_main.cpp).
void serve_timed(const std::string& test, timed::Server& server);

// Every test of the exercise, in order (for --all: the reference observations).
std::vector<std::string> all_tests();

// The value of an option --NAME=VALUE given to the program, or fallback.
std::string option(const std::string& name, const std::string& fallback = "");

}  // namespace grader::probe
