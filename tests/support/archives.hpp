// Archives for the batch tests, written with libarchive: a folder as a .zip or .tar.gz, or
// entries given by name (any name, ../ included: the unpacker must refuse those).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace grader::testing {

enum class ArchiveFormat { zip, tar_gz };

// Every file under `folder`, named `prefix` + its path relative to the folder.
void write_archive(const std::filesystem::path& archive, const std::filesystem::path& folder, ArchiveFormat format,
                   const std::string& prefix = "");
// The entries as given: (name, contents).
void write_archive(const std::filesystem::path& archive, const std::vector<std::pair<std::string, std::string>>& entries,
                   ArchiveFormat format);

}  // namespace grader::testing
