// A student's file as the grader takes it from a submission's folder: a regular file of its own,
// reached through no link. A link (to the solutions, say, which the grader itself could read) or
// a second name of another file (a hard link) is refused, whatever it points to.
#pragma once

#include <filesystem>
#include <string>

namespace grader {

struct HandedInFile {
    std::string text;
    std::string problem;  // empty when taken; else why not, naming the file
};

HandedInFile read_handed_in_file(const std::filesystem::path& source_dir, const std::filesystem::path& relative);

}  // namespace grader
