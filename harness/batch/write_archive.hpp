// Archives written with libarchive: a folder as a .zip or .tar.gz, or entries given by name
// (any name, ../ included, for the tests: the unpacker must refuse those). For the benchmark's
// generated class, the tests' archives, and packages the grader hands out.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace grader {

enum class ArchiveFormat { zip, tar_gz };

// Every file under `folder`, named `prefix` + its path relative to the folder.
void write_archive(const std::filesystem::path& archive, const std::filesystem::path& folder, ArchiveFormat format,
                   const std::string& prefix = "");
// The entries as given: (name, contents).
void write_archive(const std::filesystem::path& archive, const std::vector<std::pair<std::string, std::string>>& entries,
                   ArchiveFormat format);

}  // namespace grader
