#include "clear_way.hpp"

namespace grader {

namespace fs = std::filesystem;

void clear_way(const fs::path& root, const fs::path& file)
{
    std::error_code ec;
    fs::file_status const root_status = fs::symlink_status(root, ec);
    if (fs::exists(root_status) && (fs::is_symlink(root_status) || !fs::is_directory(root_status)))
        fs::remove(root);  // the folder itself a link, or a file where it must be (red team 11)
    fs::create_directories(root);
    fs::path reached = root;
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
