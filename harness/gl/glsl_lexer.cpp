#include "glsl_lexer.hpp"

#include <cctype>
#include <cstdio>

namespace grader {

namespace {

bool starts_identifier(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool continues_identifier(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// What no shader needs and the two readings could disagree on, anywhere in the text, comments
// included: a `*\`-newline-`/` closes a comment for the preprocessor only, and a carriage return
// alone ends a line for it only (its lines end at \r, \n, \r\n and \n\r; with every \r followed
// by \n, each of its line ends holds one \n, where this check's lines end).
void find_unreadable_bytes(const std::string& text, std::vector<GlslProblem>& problems)
{
    int line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        unsigned char const c = static_cast<unsigned char>(text[i]);
        int const column = int(i - line_start) + 1;
        if (c == '\n') {
            ++line;
            line_start = i + 1;
        } else if ((c < 0x20 && c != '\t' && c != '\r' && c != '\f' && c != '\v') || c == 0x7f) {
            char code[8];
            std::snprintf(code, sizeof code, "0x%02x", unsigned(c));
            problems.push_back({line, column, std::string("a control character (byte ") + code +
                                                  ") has no place in a shader: the driver would stop reading at it"});
        } else if (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) {
            // the driver's preprocessor ends a line at \r, \n\r and \r\n alike, where this check
            // ends it at \n: a `//` comment would end there for the driver alone (red team 48)
            problems.push_back({line, column, "a carriage return not followed by a line feed (an old Mac line end) "
                                              "ends a line for the driver only: save the file with Unix or "
                                              "Windows line ends"});
        } else if (c == '\\') {
            std::size_t j = i + 1;
            while (j < text.size() && (text[j] == ' ' || text[j] == '\t' || text[j] == '\r'))
                ++j;
            if (j == text.size() || text[j] == '\n')
                problems.push_back({line, column, "a backslash at the end of a line joins the next line to it: "
                                                  "write the line whole"});
        }
    }
}

}  // namespace

GlslTokens lex_glsl(const std::string& text)
{
    GlslTokens out;
    find_unreadable_bytes(text, out.problems);
    int line = 1;
    std::size_t line_start = 0;
    bool first_on_line = true;
    std::size_t i = 0;
    auto const column_of = [&](std::size_t at) { return int(at - line_start) + 1; };
    while (i < text.size()) {
        char const c = text[i];
        if (c == '\n') {
            ++line;
            line_start = ++i;
            first_on_line = true;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++i;
        } else if (text.compare(i, 2, "//") == 0) {
            while (i < text.size() && text[i] != '\n')
                ++i;
            out.comments.push_back({line, line});
            first_on_line = false;
        } else if (text.compare(i, 2, "/*") == 0) {
            std::size_t const end = text.find("*/", i + 2);
            if (end == std::string::npos) {
                out.problems.push_back({line, column_of(i), "this comment is never closed (no `*/` after it): it would "
                                                            "swallow the harness's code that follows your file"});
                return out;
            }
            int const first_line = line;
            for (std::size_t k = i; k < end; ++k)
                if (text[k] == '\n') {
                    ++line;
                    line_start = k + 1;
                }
            out.comments.push_back({first_line, line});
            i = end + 2;
            first_on_line = false;
        } else {
            GlslToken token{GlslToken::Kind::punctuation, "", line, column_of(i), first_on_line};
            std::size_t const start = i;
            if (starts_identifier(c)) {
                token.kind = GlslToken::Kind::identifier;
                while (i < text.size() && continues_identifier(text[i]))
                    ++i;
            } else if (is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
                token.kind = GlslToken::Kind::number;  // the preprocessor's number: digits, letters, dots, e+ and e-
                ++i;
                while (i < text.size()) {
                    bool const sign = (text[i] == '+' || text[i] == '-') && (text[i - 1] == 'e' || text[i - 1] == 'E');
                    if (!continues_identifier(text[i]) && text[i] != '.' && !sign)
                        break;
                    ++i;
                }
            } else {
                ++i;
            }
            token.text = text.substr(start, i - start);
            out.tokens.push_back(std::move(token));
            first_on_line = false;
        }
    }
    return out;
}

}  // namespace grader
