// Whole files in and out, with errors that name the file: what the batch, the packages and the
// command line write and read back (reports, summaries, pages, kits).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace grader {

std::string read_text(const std::filesystem::path& path);                      // throws "cannot read PATH"
void write_text(const std::filesystem::path& path, const std::string& text);   // makes its folder; throws "cannot write PATH"
nlohmann::json read_json_or_null(const std::filesystem::path& path);           // null when missing or malformed

}  // namespace grader
