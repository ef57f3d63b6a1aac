#pragma once
// Whether a path is a folder or lies under it, element by element (the file system is not asked).
#include <algorithm>
#include <filesystem>

namespace grader {

inline bool inside_folder(const std::filesystem::path& path, const std::filesystem::path& folder)
{
    auto const [end, _] = std::mismatch(folder.begin(), folder.end(), path.begin(), path.end());
    return end == folder.end();
}

}  // namespace grader
