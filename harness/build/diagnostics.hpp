// The compiler's messages, read into file, line, column, severity and text.
#pragma once

#include <string>
#include <vector>

namespace grader {

struct Diagnostic {
    std::string file;
    int line = 0;
    int column = 0;
    std::string severity;  // error, warning, note
    std::string message;
};

// Reads GCC's "FILE:LINE:COL: SEVERITY: MESSAGE" lines (and the linker's "FILE:LINE: ..." and
// "undefined reference" lines) out of its output.
std::vector<Diagnostic> parse_diagnostics(const std::string& compiler_output);

// The output with every occurrence of from replaced by to (a scratch path by the student's).
std::string replace_all(std::string text, const std::string& from, const std::string& to);

}  // namespace grader
