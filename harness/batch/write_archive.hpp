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

struct ArchiveEntry {
    std::string name;  // the path in the archive
    std::string contents;
    bool executable = false;
};

// Every file under `folder`, named `prefix` + its path relative to the folder, executable if it is.
void write_archive(const std::filesystem::path& archive, const std::filesystem::path& folder, ArchiveFormat format,
                   const std::string& prefix = "");
// The entries as given.
void write_archive(const std::filesystem::path& archive, const std::vector<ArchiveEntry>& entries, ArchiveFormat format);
// An entry for a file on disk.
ArchiveEntry entry_of_file(const std::filesystem::path& file, const std::string& name);

}  // namespace grader
