// What sim is given of a student's file: the text as the compiler would read it, as far as hiding a
// copy goes, with its lines where they were (so that sim's line numbers are the file's).
//   - line endings made \n (a file of lone \r is one line to sim), and a last line ended;
//   - line splices (backslash, newline) joined: sim reads a backslash as a token, so a splice every
//     few tokens hid a copy entirely (red team 21); a joined line's text sits on its first line,
//     its other lines left blank;
//   - object-like macros expanded where they are used, their #define and #undef lines left blank:
//     `#define E` then ` E ` every twenty tokens hid a copy too, and so did a body put in one macro.
// Function-like macros and #if are left as they are.
//
// And which texts are not worth comparing: a text of few distinct runs of tokens (the same passage
// again and again, renamed or not, one word repeated) makes sim run for minutes (three 12 KB files
// of one word took four, red team 21), and says nothing of its author but that it is odd: the
// report lists it.
#pragma once

#include <string>
#include <vector>

namespace grader {

std::string as_compared(const std::string& text);

// A text's lines, ended by \n, \r\n or \r (a last line need not be ended): sim's line numbers.
std::vector<std::string> text_lines(const std::string& text);

// Whether fewer than a quarter of the text's runs of 8 tokens are different, a text of more than 400
// tokens (comments left out, names and numbers each one token, as sim reads them).
bool too_repetitive(const std::string& text);

}  // namespace grader
