// A student's .zip or .tar.gz unpacked with libarchive, defensively: regular files and folders
// only (no symbolic links, devices or absolute paths, nothing that climbs out with ..; a hard
// link is a copy of the entry it names), and caps on the number of entries and the bytes
// written, so that a zip bomb stops early.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct UnpackLimits {
    std::size_t entries = 5000;
    std::size_t total_bytes = std::size_t(64) << 20;  // every entry's bytes, those passed over too
    double seconds = 60;                              // to unpack it all
};

bool is_archive_name(const std::filesystem::path& path);   // .zip .tar.gz .tgz .tar .tar.xz .tar.bz2
std::string archive_stem(const std::filesystem::path& path);  // alice.tar.gz -> alice

// Throws std::runtime_error naming the archive and the entry when it cannot be read or breaks
// a rule. A hard link to an entry unpacked before it is a copy of that entry; the entries it
// passed over (symbolic links, devices, hard links to nothing it holds) are not an error, and
// are returned, each with why: "bresenham.cpp (a symbolic link)".
std::vector<std::string> unpack_archive(const std::filesystem::path& archive, const std::filesystem::path& into,
                    const UnpackLimits& limits = {});

}  // namespace grader
