#include "handed_in_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace grader {

HandedInFile read_handed_in_file(const fs::path& source_dir, const fs::path& relative)
{
    fs::path const file = source_dir / relative;
    fs::path reached = source_dir;
    for (fs::path const& part : relative) {  // no folder or file below the submission's is a link
        reached /= part;
        std::error_code error;
        if (fs::is_symlink(fs::symlink_status(reached, error)))
            return {"", reached.string() + " is a link: hand in the file itself"};
    }
    int const fd = open(file.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        return {"", file.string() + " not found"};
    struct stat st {};
    std::string problem;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
        problem = file.string() + " is not a regular file";
    else if (st.st_nlink > 1)
        problem = file.string() + " has other names (a hard link): hand in a copy of its own";
    else if (st.st_size > max_handed_in_bytes)
        problem = file.string() + " is larger than " + std::to_string(max_handed_in_bytes >> 20) +
                  " MiB: hand in the source file itself";
    std::string text;
    char buffer[1 << 16];
    for (ssize_t n; problem.empty() && (n = read(fd, buffer, sizeof buffer)) != 0;) {
        if (n < 0) {
            problem = file.string() + " cannot be read";
            break;
        }
        text.append(buffer, std::size_t(n));
        if (text.size() > std::size_t(max_handed_in_bytes))  // it grew while read
            problem = file.string() + " is larger than " + std::to_string(max_handed_in_bytes >> 20) + " MiB";
    }
    close(fd);
    return {problem.empty() ? text : "", problem};
}

}  // namespace grader
