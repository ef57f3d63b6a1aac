// One way to read a whole file, for both sides of the trust boundary (header only: the test
// programs have no library of the engine's): its bytes, or nothing when it cannot be read. The
// caller says what the file was for (files/text_files.hpp's read_text: "cannot read PATH").
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace grader {

inline std::optional<std::string> read_whole_file(const std::filesystem::path& path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))  // which opens, and then fails to read
        return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad())
        return std::nullopt;
    return text.str();
}

}  // namespace grader
