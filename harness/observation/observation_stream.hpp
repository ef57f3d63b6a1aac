// The line protocol between a test program and the grader. One JSON object per line:
//   {"begin": "TEST"}                 a test starts (the grader's clock for it starts too)
//   {"case": K, "value": V}           the value the student's code gave for case K
//   {"error": "MESSAGE"}              the test ended with an exception
//   {"end": "TEST"}                   the test is complete
// The program writes it to file descriptor 3; the grader reads it and judges the values. Nothing
// in it is a verdict: a forged line can only claim values, and values are judged. It carries no
// time: times are the kernel's accounting of the process, read by the grader (run/).
#pragma once

#include "codec.hpp"

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace grader {

// Child side.
class ObservationWriter {
public:
    explicit ObservationWriter(int fd) : fd_(fd) {}
    void begin(const std::string& test);
    void value(int case_index, const json& value);
    void error(const std::string& message);
    void end(const std::string& test);

private:
    void write_line(const json& record, bool flush);
    void flush();
    int fd_;
    std::string buffer_;
};

// What the grader read about one test.
struct TestObservations {
    bool begun = false;
    bool ended = false;
    std::string error;             // the exception's message, when one was reported
    std::string protocol_problem;  // a line that broke the protocol (unreadable, duplicate...)
    std::map<int, json> values;    // by case index
};

// Parent side: fed with bytes as they arrive.
class ObservationReader {
public:
    void feed(std::string_view bytes);
    void finish();  // end of stream: a last line without newline is read too

    const std::map<std::string, TestObservations>& tests() const { return tests_; }
    // the test that has begun and not ended, or empty
    const std::string& current_test() const { return current_; }
    int begun_count() const { return begun_count_; }
    std::size_t bytes_read() const { return bytes_read_; }

private:
    void read_line(std::string_view line);
    std::string pending_;
    std::string current_;
    std::map<std::string, TestObservations> tests_;
    int begun_count_ = 0;
    std::size_t bytes_read_ = 0;
    bool skipping_ = false;  // the rest of a line too long to read
    static constexpr std::size_t max_line_bytes = std::size_t(1) << 20;
};

}  // namespace grader
