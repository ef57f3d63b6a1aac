// Under a seed, a C++ exercise's test program, which holds the student's code, is not given the
// seed: from it and the public code that draws, a file could make the same cases and undo their
// moves (red team 6). The grader runs the reference's program first on the drawn cases, and it
// writes them (--write-cases=FILE: every list of cases it made, as data, without their labels,
// which say how each case was moved); the student's program reads them (--cases=FILE) instead of
// drawing. tests_for_seed (cases/seed.hpp) does both for a list whose types have a to_json and a
// from_json (cases/case_codec.hpp); the GLSL exercises' programs are the harness's own, and draw.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <type_traits>
#include <utility>

namespace grader::cases {

void record_cases();  // from now on, keep every list made (the reference's --write-cases)
bool recording_cases();
void record(const std::string& list, nlohmann::json cases);
void write_recorded_cases(const std::string& file);  // CBOR

void receive_cases(const std::string& file);  // before the first list is made (--cases)
bool cases_received();
const nlohmann::json& received(const std::string& list);  // throws when the file has no such list

// Whether a list of T can be sent: T has a to_json (found by argument-dependent lookup).
template <class T, class = void>
struct sendable : std::false_type {};
template <class T>
struct sendable<T, std::void_t<decltype(to_json(std::declval<nlohmann::json&>(), std::declval<const T&>()))>>
    : std::true_type {};

}  // namespace grader::cases
