// Fingerprints that decide whether a batch grades a submission again: what was handed in, the
// rubric, and the grader itself (its program, its toolchain, the reference observations). xxHash
// (Debian's libxxhash): fast, stable across runs and machines, not meant to resist forgery; a
// student can only ever collide with their own earlier submission.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

// Over the files' names (relative to `folder`) and contents, in name order.
std::string folder_key(const std::filesystem::path& folder);
// Over the files' contents, in the order given; a missing file counts as empty.
std::string files_key(const std::vector<std::filesystem::path>& files);
// Over a text.
std::string text_key(const std::string& text);

}  // namespace grader
