#include "similarity/compared_text.hpp"

#include <cctype>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace grader {

namespace {

constexpr int expansion_depth = 4;  // a macro's body may use another, this deep

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// `line` with each whole word that names a macro replaced by its body
std::string expanded(const std::string& line, const std::map<std::string, std::string>& macros)
{
    std::string text = line;
    for (int depth = 0; depth < expansion_depth && !macros.empty(); ++depth) {
        std::string out;
        bool changed = false;
        for (std::size_t k = 0; k < text.size();) {
            if (!is_word_char(text[k])) {
                out += text[k++];
                continue;
            }
            std::size_t end = k;
            while (end < text.size() && is_word_char(text[end]))
                ++end;
            std::string const word = text.substr(k, end - k);
            auto const it = std::isdigit(static_cast<unsigned char>(word[0])) ? macros.end() : macros.find(word);
            if (it != macros.end()) {
                out += " " + it->second + " ";
                changed = true;
            }
            else
                out += word;
            k = end;
        }
        text = out;
        if (!changed)
            break;
    }
    return text;
}

// "#  define NAME body" -> (NAME, body), object-like only; nullopt-like empty name otherwise
bool directive(const std::string& line, std::string& name, std::string& word, std::string& rest)
{
    std::size_t k = line.find_first_not_of(" \t");
    if (k == std::string::npos || line[k] != '#')
        return false;
    k = line.find_first_not_of(" \t", k + 1);
    if (k == std::string::npos)
        return false;
    std::size_t end = k;
    while (end < line.size() && is_word_char(line[end]))
        ++end;
    word = line.substr(k, end - k);
    k = line.find_first_not_of(" \t", end);
    if (k == std::string::npos) {
        name.clear();
        rest.clear();
        return true;
    }
    end = k;
    while (end < line.size() && is_word_char(line[end]))
        ++end;
    name = line.substr(k, end - k);
    rest = end < line.size() ? line.substr(end) : "";
    return true;
}

}  // namespace

std::vector<std::string> text_lines(const std::string& text)
{
    std::vector<std::string> lines(1);
    for (std::size_t k = 0; k < text.size(); ++k) {
        if (text[k] == '\r' || text[k] == '\n') {
            if (text[k] == '\r' && k + 1 < text.size() && text[k + 1] == '\n')
                ++k;
            lines.emplace_back();
        }
        else
            lines.back() += text[k];
    }
    if (lines.back().empty())
        lines.pop_back();
    return lines;
}

std::string as_compared(const std::string& text)
{
    std::vector<std::string> const lines = text_lines(text);

    std::map<std::string, std::string> macros;
    std::string out;
    for (std::size_t first = 0; first < lines.size();) {
        // a logical line: joined over its splices
        std::string logical;
        std::size_t last = first;
        for (;;) {
            std::string const& physical = lines[last];
            if (!physical.empty() && physical.back() == '\\' && last + 1 < lines.size()) {
                logical += physical.substr(0, physical.size() - 1) + " ";
                ++last;
                continue;
            }
            logical += physical;
            break;
        }
        std::string name, word, rest;
        std::string shown = logical;
        if (directive(logical, name, word, rest) && !name.empty()) {
            if (word == "define" && (rest.empty() || rest[0] != '(')) {  // object-like
                macros[name] = rest;
                shown.clear();
            }
            else if (word == "undef") {
                macros.erase(name);
                shown.clear();
            }
        }
        else
            shown = expanded(logical, macros);
        out += shown + "\n";
        for (std::size_t k = first + 1; k <= last; ++k)
            out += "\n";
        first = last + 1;
    }
    return out;
}

bool too_repetitive(const std::string& text)
{
    // tokens as sim sees them, nearly: no comments, every name one token, every number another
    std::vector<std::string> tokens;
    for (std::size_t k = 0; k < text.size();) {
        char const c = text[k];
        if (c == '/' && k + 1 < text.size() && text[k + 1] == '/') {
            k = text.find('\n', k);
            k = k == std::string::npos ? text.size() : k;
        }
        else if (c == '/' && k + 1 < text.size() && text[k + 1] == '*') {
            k = text.find("*/", k + 2);
            k = k == std::string::npos ? text.size() : k + 2;
        }
        else if (is_word_char(c)) {
            bool const number = std::isdigit(static_cast<unsigned char>(c));
            while (k < text.size() && (is_word_char(text[k]) || (number && text[k] == '.')))
                ++k;
            tokens.push_back(number ? "N" : "I");
        }
        else {
            if (!std::isspace(static_cast<unsigned char>(c)))
                tokens.emplace_back(1, c);
            ++k;
        }
    }
    constexpr std::size_t run = 8;
    if (tokens.size() <= 400)
        return false;
    std::set<std::string> runs;
    for (std::size_t k = 0; k + run <= tokens.size(); ++k) {
        std::string joined;
        for (std::size_t j = k; j < k + run; ++j)
            joined += tokens[j] + ' ';
        runs.insert(std::move(joined));
    }
    // code written by hand: half its runs or more are different (0.52 to 1 for the solutions and
    // the alternatives); the reference twenty times over, renamed or not: 0.04
    return 4 * runs.size() < tokens.size() - run + 1;
}

}  // namespace grader
