#include "csv.hpp"

#include <cstdlib>

namespace grader {

namespace {

bool is_number(const std::string& text)
{
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size();
}

}  // namespace

std::string csv_field(const std::string& raw)
{
    // a spreadsheet runs a cell that begins with = + - @ as a formula: a name such as "-C2-C3" or
    // "=HYPERLINK(...)" (a student's folder, red team 11) is text, marked by a leading '
    std::string const text = !raw.empty() && std::string("=+-@\t\r").find(raw[0]) != std::string::npos && !is_number(raw)
                                 ? "'" + raw
                                 : raw;
    if (text.find_first_of(",\"\r\n") == std::string::npos)
        return text;
    std::string quoted = "\"";
    for (char c : text)
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::string csv_row(const std::vector<std::string>& fields)
{
    std::string row;
    for (std::size_t k = 0; k < fields.size(); ++k)
        row += (k ? "," : "") + csv_field(fields[k]);
    return row + "\n";
}

}  // namespace grader
