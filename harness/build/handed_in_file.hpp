// A student's file as the grader takes it from a submission's folder: a regular file of its own,
// reached through no link. A link (to the solutions, say, which the grader itself could read) or
// a second name of another file (a hard link) is refused, whatever it points to, and so is
// anything but a regular file (a FIFO, a device) or a file over max_handed_in_bytes.
#pragma once

#include <filesystem>
#include <string>

namespace grader {

struct HandedInFile {
    std::string text;
    std::string problem;  // empty when taken; else why not, naming the file
};

// a source file, however long its comments: more is not one
inline constexpr long max_handed_in_bytes = 1L << 20;

HandedInFile read_handed_in_file(const std::filesystem::path& source_dir, const std::filesystem::path& relative);

}  // namespace grader
