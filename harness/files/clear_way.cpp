#include "clear_way.hpp"

namespace grader {

namespace fs = std::filesystem;

void clear_way(const fs::path& root, const fs::path& file)
{
    fs::create_directories(root);
    fs::path reached = root;
    std::error_code ec;
    for (fs::path const& part : file.lexically_relative(root)) {
        reached /= part;
        fs::file_status const status = fs::symlink_status(reached, ec);
        bool const last = reached == file;
        // a link, a file where a folder must be, and the file itself: a hard link to another
        // student's file would be written through as surely as a symbolic one
        if (fs::exists(status) && (fs::is_symlink(status) || !fs::is_directory(status)))
            fs::remove(reached);
        if (!last)
            fs::create_directory(reached, ec);
    }
}

}  // namespace grader
