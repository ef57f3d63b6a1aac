#include "observation_stream.hpp"

#include "whole_io.hpp"

#include <cerrno>
#include <utility>
#include <unistd.h>

namespace grader {

namespace {

// How deep a line's arrays and objects nest, outside its strings: a value nested many thousands
// deep would cost the grader its stack where it is copied, printed or destroyed.
constexpr int max_nesting = 32;

bool nests_too_deep(std::string_view line)
{
    int depth = 0;
    bool in_string = false, escaped = false;
    for (char const c : line) {
        if (in_string) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_nesting)
                return true;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return false;
}

}  // namespace

void ObservationWriter::write_line(const json& record, bool flush_now)
{
    buffer_ += record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    buffer_ += '\n';
    if (flush_now || buffer_.size() > 65536)
        flush();
}

void ObservationWriter::flush()
{
    write_whole(fd_, buffer_.data(), buffer_.size());
    buffer_.clear();
}

void ObservationWriter::begin(const std::string& test) { write_line({{"begin", test}}, true); }
void ObservationWriter::value(int case_index, const json& value)
{
    write_line({{"case", case_index}, {"value", value}}, false);
}
void ObservationWriter::error(const std::string& message) { write_line({{"error", message}}, true); }
void ObservationWriter::end(const std::string& test) { write_line({{"end", test}}, true); }
void ObservationReader::feed(std::string_view bytes)
{
    bytes_read_ += bytes.size();
    pending_.append(bytes);
    std::size_t start = 0;
    for (std::size_t newline; (newline = pending_.find('\n', start)) != std::string::npos; start = newline + 1)
        read_line(std::string_view(pending_).substr(start, newline - start));
    pending_.erase(0, start);
    if (pending_.size() > max_line_bytes) {  // not read as JSON: it would cost the grader its size many times
        if (!current_.empty() && tests_[current_].protocol_problem.empty())
            tests_[current_].protocol_problem = "the test program wrote an observation line longer than 1 MiB";
        pending_.clear();
        skipping_ = true;
    }
}

void ObservationReader::finish()
{
    if (!pending_.empty())
        read_line(pending_);
    pending_.clear();
}

void ObservationReader::read_line(std::string_view line)
{
    if (std::exchange(skipping_, false) || line.empty())  // the end of a line too long to read
        return;
    auto complain = [&](const std::string& problem) {
        if (!current_.empty() && tests_[current_].protocol_problem.empty())
            tests_[current_].protocol_problem = problem;
    };
    if (nests_too_deep(line)) {
        complain("the test program wrote an observation nested deeper than " + std::to_string(max_nesting) + " levels");
        return;
    }
    json record = json::parse(line, nullptr, false);
    if (!record.is_object()) {
        complain("the test program wrote an unreadable observation line");
        return;
    }
    if (auto it = record.find("begin"); it != record.end() && it->is_string()) {
        current_ = it->get<std::string>();
        TestObservations& test = tests_[current_];
        if (test.begun)
            test.protocol_problem = "the test began twice";
        test.begun = true;
        ++begun_count_;
    } else if (auto it = record.find("end"); it != record.end() && it->is_string()) {
        if (it->get<std::string>() != current_)
            complain("the test program ended a test it had not begun");
        else
            tests_[current_].ended = true;
        current_.clear();
    } else if (auto it = record.find("error"); it != record.end() && it->is_string()) {
        if (!current_.empty())
            tests_[current_].error = it->get<std::string>();
    } else if (record.contains("case") && record["case"].is_number_integer() && record.contains("value")) {
        if (current_.empty())
            return;  // a value outside any test: ignored
        // moved, not copied: a render's value is thousands of numbers
        auto [where, inserted] = tests_[current_].values.emplace(record["case"].get<int>(), std::move(record["value"]));
        if (!inserted)
            complain("case " + std::to_string(where->first) + " was observed twice");
    } else {
        complain("the test program wrote an unknown observation line");
    }
}

}  // namespace grader
