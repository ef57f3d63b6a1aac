#include "unpack_archive.hpp"

#include <archive.h>
#include <archive_entry.h>

#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace grader {

namespace fs = std::filesystem;

namespace {

constexpr const char* archive_extensions[] = {".tar.gz", ".tar.xz", ".tar.bz2", ".tgz", ".tar", ".zip"};

bool ends_with(const std::string& s, const std::string& end)
{
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

std::string lower(std::string s)
{
    for (char& c : s)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// The entry's path, when it stays inside: relative, without "..", not empty.
// No file of a submission lies deeper or has a longer name than this: such an entry is passed
// over (unpacked, it would exceed what the file system allows, or the grader's open files).
constexpr std::size_t longest_entry_name = 1024;
constexpr int deepest_entry = 32;

int depth_of(const fs::path& path) { return int(std::distance(path.begin(), path.end())); }

// An entry's name as a message shows it: at most 120 characters.
std::string shown(const std::string& name) { return name.size() <= 120 ? name : name.substr(0, 100) + "... (" + std::to_string(name.size()) + " characters)"; }

bool safe_relative(const fs::path& path)
{
    if (path.empty() || path.is_absolute())
        return false;
    for (fs::path const& part : path)
        if (part == "..")
            return false;
    return true;
}

}  // namespace

bool is_archive_name(const fs::path& path)
{
    std::string const name = lower(path.filename().string());
    for (const char* extension : archive_extensions)
        if (ends_with(name, extension) && name.size() > std::string(extension).size())
            return true;
    return false;
}

std::string archive_stem(const fs::path& path)
{
    std::string const name = path.filename().string();
    for (const char* extension : archive_extensions)
        if (ends_with(lower(name), extension))
            return name.substr(0, name.size() - std::string(extension).size());
    return name;
}

void unpack_archive(const fs::path& archive_path, const fs::path& into, const UnpackLimits& limits)
{
    std::unique_ptr<archive, int (*)(archive*)> reader(archive_read_new(), archive_read_free);
    archive_read_support_filter_all(reader.get());
    archive_read_support_format_zip(reader.get());
    archive_read_support_format_tar(reader.get());
    archive_read_support_format_gnutar(reader.get());
    std::string const name = archive_path.filename().string();
    if (archive_read_open_filename(reader.get(), archive_path.c_str(), 1 << 16) != ARCHIVE_OK)
        throw std::runtime_error(name + ": cannot be read as an archive: " + archive_error_string(reader.get()));

    std::size_t entries = 0, written = 0;
    archive_entry* entry = nullptr;
    for (int r; (r = archive_read_next_header(reader.get(), &entry)) != ARCHIVE_EOF;) {
        if (r < ARCHIVE_WARN)
            throw std::runtime_error(name + ": damaged after " + std::to_string(entries) +
                                     " entries: " + archive_error_string(reader.get()));
        if (++entries > limits.entries)
            throw std::runtime_error(name + ": more than " + std::to_string(limits.entries) + " entries");
        std::string const raw = archive_entry_pathname(entry) ? archive_entry_pathname(entry) : "";
        fs::path const relative = fs::path(raw).lexically_normal();
        if (!safe_relative(relative))
            throw std::runtime_error(name + ": the entry " + shown(raw) + " points outside the archive");
        if (raw.size() > longest_entry_name || depth_of(relative) > deepest_entry)
            continue;
        if (archive_entry_filetype(entry) == AE_IFDIR) {
            fs::create_directories(into / relative);
            continue;
        }
        if (archive_entry_filetype(entry) != AE_IFREG)
            continue;  // links, devices: not what a submission is made of
        fs::create_directories((into / relative).parent_path());
        std::ofstream out(into / relative, std::ios::binary);
        char buffer[1 << 16];
        for (la_ssize_t n; (n = archive_read_data(reader.get(), buffer, sizeof buffer)) != 0;) {
            if (n < 0)
                throw std::runtime_error(name + ": " + shown(relative.string()) + ": " + archive_error_string(reader.get()));
            written += std::size_t(n);
            if (written > limits.total_bytes)
                throw std::runtime_error(name + ": unpacks to more than " + std::to_string(limits.total_bytes >> 20) +
                                         " MiB");
            out.write(buffer, n);
        }
        if (!out)
            throw std::runtime_error(name + ": cannot write " + shown(relative.string()));
    }
}

}  // namespace grader
