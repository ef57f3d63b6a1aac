#include "diagnostics.hpp"

#include <regex>
#include <sstream>

namespace grader {

std::vector<Diagnostic> parse_diagnostics(const std::string& output)
{
    constexpr std::size_t max_line = 2000;
    static std::regex const located(R"(^(.+?):(\d+):(?:(\d+):)? (fatal error|error|warning|note): (.*)$)");
    static std::regex const undefined(R"(^(.*): (undefined reference to .*)$)");
    static std::regex const in_function(R"(^(.+?):function (.+): error: (.*)$)");  // gold's
    std::vector<Diagnostic> diagnostics;
    std::istringstream lines(output);
    for (std::string line; std::getline(lines, line);) {
        // std::regex recurses once a character: GCC echoing a student's line of 300 000 overflowed
        // the grader's stack (a random class's garbage file). A message's head is all it reads.
        if (line.size() > max_line)
            line.resize(max_line);
        std::smatch m;
        if (std::regex_match(line, m, located)) {
            Diagnostic d;
            d.file = m[1];
            d.line = std::stoi(m[2]);
            d.column = m[3].matched ? std::stoi(m[3]) : 0;
            d.severity = m[4] == "fatal error" ? "error" : std::string(m[4]);
            d.message = m[5];
            diagnostics.push_back(d);
        } else if (std::regex_match(line, m, in_function)) {
            diagnostics.push_back({m[1], 0, 0, "error", std::string(m[3]) + " (in " + std::string(m[2]) + ")"});
        } else if (std::regex_match(line, m, undefined)) {
            diagnostics.push_back({m[1], 0, 0, "error", m[2]});
        }
    }
    return diagnostics;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to)
{
    if (from.empty())
        return text;
    for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
        text.replace(at, from.size(), to);
    return text;
}

}  // namespace grader
