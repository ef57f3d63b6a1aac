// A GLSL text cut into tokens, the way the driver's preprocessor cuts it, for the checks of a
// student's file (gl/student_shader_check.hpp) and the names of the harness's shaders.
//
// Comments are dropped. What the preprocessor and this lexer could read differently is a problem,
// not a guess: a backslash that continues a line (a directive, or a `//` comment, would go on
// onto the next line), a `/*` never closed (it would swallow the harness's code after the file),
// and control characters (a NUL ends the text the driver is given, and the harness's code with it).
#pragma once

#include <string>
#include <vector>

namespace grader {

struct GlslToken {
    enum class Kind { identifier, number, punctuation };
    Kind kind;
    std::string text;
    int line = 0, column = 0;
    bool first_on_line = false;  // only white space before it on its line (no comment either)
};

struct GlslComment {
    int first_line = 0, last_line = 0;  // a block comment's lines; a `//` comment's line twice
};

struct GlslProblem {
    int line = 0, column = 0;
    std::string message;
};

struct GlslTokens {
    std::vector<GlslToken> tokens;
    std::vector<GlslComment> comments;
    std::vector<GlslProblem> problems;
};

GlslTokens lex_glsl(const std::string& text);

}  // namespace grader
