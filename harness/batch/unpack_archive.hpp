// A student's .zip or .tar.gz unpacked with libarchive, defensively: regular files and folders
// only (no links, devices or absolute paths, nothing that climbs out with ..), and caps on the
// number of entries and the bytes written, so that a zip bomb stops early.
#pragma once

#include <cstddef>
#include <filesystem>

namespace grader {

struct UnpackLimits {
    std::size_t entries = 5000;
    std::size_t total_bytes = std::size_t(64) << 20;  // every entry's bytes, those passed over too
    double seconds = 60;                              // to unpack it all
};

bool is_archive_name(const std::filesystem::path& path);   // .zip .tar.gz .tgz .tar .tar.xz .tar.bz2
std::string archive_stem(const std::filesystem::path& path);  // alice.tar.gz -> alice

// Throws std::runtime_error naming the archive and the entry when it cannot be read or breaks
// a rule; the entries it skipped (links and such) are not an error.
void unpack_archive(const std::filesystem::path& archive, const std::filesystem::path& into,
                    const UnpackLimits& limits = {});

}  // namespace grader
