#include "csv.hpp"

namespace grader {

std::string csv_field(const std::string& text)
{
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
