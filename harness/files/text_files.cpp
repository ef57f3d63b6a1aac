#include "text_files.hpp"

#include "files/whole_file.hpp"

#include <atomic>
#include <cerrno>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace grader {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path)
{
    std::optional<std::string> text = read_whole_file(path);
    if (!text)
        throw std::runtime_error("cannot read " + path.string());
    return *text;
}

void write_text(const fs::path& path, const std::string& text)
{
    if (path.has_parent_path())
        fs::create_directories(path.parent_path());
    static std::atomic<unsigned> counter{0};
    fs::path const fresh = path.string() + ".new-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
    int const fd = open(fresh.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);  // the umask applies
    bool written = fd >= 0;
    for (std::size_t at = 0; written && at < text.size();) {
        ssize_t const n = write(fd, text.data() + at, text.size() - at);
        written = n > 0;
        at += written ? std::size_t(n) : 0;
    }
    if (fd >= 0 && close(fd) != 0)
        written = false;
    if (!written || rename(fresh.c_str(), path.c_str()) != 0) {
        int const error = errno;
        unlink(fresh.c_str());
        throw std::runtime_error("cannot write " + path.string() + ": " + std::generic_category().message(error));
    }
}

nlohmann::json read_json_or_null(const fs::path& path)
{
    bool whole = false;  // a plain file read whole: not a folder, a link, a device or a FIFO (red team 38: a hang)
    std::optional<std::string> const text = read_start(path, std::size_t(256) << 20, &whole);
    if (!text || !whole)
        return nullptr;
    nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    return j.is_discarded() ? nullptr : j;
}

std::optional<std::string> read_start(const fs::path& path, std::size_t cap, bool* whole)
{
    int const fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    struct stat st{};
    if (fd < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        if (fd >= 0)
            close(fd);
        return std::nullopt;
    }
    std::string text(std::min(cap, std::size_t(st.st_size)), '\0');
    std::size_t at = 0;
    for (ssize_t n; at < text.size() && (n = read(fd, text.data() + at, text.size() - at)) > 0;)
        at += std::size_t(n);
    close(fd);
    text.resize(at);
    if (whole)
        *whole = std::size_t(st.st_size) <= cap && at == std::size_t(st.st_size);
    return text;
}

}  // namespace grader
