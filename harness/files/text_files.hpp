// Whole files in and out, with errors that name the file: what the batch, the packages and the
// command line write and read back (reports, summaries, pages, kits).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace grader {

std::string read_text(const std::filesystem::path& path);                      // throws "cannot read PATH"
// Makes its folder; writes a new file beside PATH and renames it over PATH, so that a link left at
// PATH (in a report's folder that a submission shipped) is replaced, never followed, and a reader
// sees the old file or the new one, whole. Throws "cannot write PATH".
void write_text(const std::filesystem::path& path, const std::string& text);
nlohmann::json read_json_or_null(const std::filesystem::path& path);  // null when missing, malformed or not a plain file
// A regular file's first `cap` bytes, read through no link (nothing for a link, a FIFO, a device);
// `whole`, when given, says whether they are all of it.
std::optional<std::string> read_start(const std::filesystem::path& path, std::size_t cap, bool* whole = nullptr);

}  // namespace grader
