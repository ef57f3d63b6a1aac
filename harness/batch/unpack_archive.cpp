#include "unpack_archive.hpp"

#include <archive.h>
#include <archive_entry.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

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

// An entry's name as a message shows it: at most 120 bytes, cut where no UTF-8 character is split.
std::string shown(const std::string& name)
{
    if (name.size() <= 120)
        return name;
    std::size_t cut = 100;
    while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80)  // a continuation byte
        --cut;
    return name.substr(0, cut) + "... (" + std::to_string(name.size()) + " bytes)";
}

constexpr std::size_t passed_over_listed = 50;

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

std::vector<std::string> unpack_archive(const fs::path& archive_path, const fs::path& into, const UnpackLimits& limits)
{
    std::vector<std::string> passed_over;
    std::unique_ptr<archive, int (*)(archive*)> reader(archive_read_new(), archive_read_free);
    archive_read_support_filter_all(reader.get());
    archive_read_support_format_zip(reader.get());
    archive_read_support_format_tar(reader.get());
    archive_read_support_format_gnutar(reader.get());
    std::string const name = archive_path.filename().string();
    if (archive_read_open_filename(reader.get(), archive_path.c_str(), 1 << 16) != ARCHIVE_OK)
        throw std::runtime_error(name + ": cannot be read as an archive: " + archive_error_string(reader.get()));

    std::size_t entries = 0, written = 0;
    auto const start = std::chrono::steady_clock::now();
    char buffer[1 << 16];
    // every entry's bytes count, those written and those passed over (libarchive decompresses an
    // entry it skips: red team 11's entry of 1 TiB of zeros, passed over for its long name, held a
    // batch for an hour), and so does the time
    auto const count = [&](la_ssize_t n, const std::string& what) {
        if (n < 0)
            throw std::runtime_error(name + ": " + shown(what) + ": " + archive_error_string(reader.get()));
        written += std::size_t(n);
        if (written > limits.total_bytes)
            throw std::runtime_error(name + ": unpacks to more than " + std::to_string(limits.total_bytes >> 20) + " MiB");
        if (std::chrono::steady_clock::now() - start > std::chrono::duration<double>(limits.seconds))
            throw std::runtime_error(name + ": takes more than " + std::to_string(int(limits.seconds)) + " s to unpack");
    };
    auto const pass_over = [&](const std::string& what) {
        for (la_ssize_t n; (n = archive_read_data(reader.get(), buffer, sizeof buffer)) != 0;)
            count(n, what);
    };
    std::set<fs::path> written_files;  // an entry given twice: the last is the one taken, and said
    std::size_t unlisted = 0;
    auto const note = [&](const std::string& what, const std::string& why) {
        if (passed_over.size() < passed_over_listed)
            passed_over.push_back(shown(what) + " (" + why + ")");
        else
            ++unlisted;
    };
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
        if (archive_entry_size_is_set(entry) && archive_entry_size(entry) > 0 &&
            written + std::size_t(archive_entry_size(entry)) > limits.total_bytes)
            throw std::runtime_error(name + ": the entry " + shown(raw.substr(0, 200)) + " declares " +
                                     std::to_string(archive_entry_size(entry) >> 20) + " MiB, more than the " +
                                     std::to_string(limits.total_bytes >> 20) + " MiB an archive may unpack to");
        if (raw.size() > longest_entry_name || depth_of(relative) > deepest_entry) {
            pass_over(raw.substr(0, 200));
            continue;
        }
        if (archive_entry_filetype(entry) == AE_IFDIR) {
            fs::create_directories(into / relative);
            pass_over(relative.string());
            continue;
        }
        if (char const* target = archive_entry_hardlink(entry)) {  // the same bytes as an entry before it
            fs::path const earlier = fs::path(target).lexically_normal();
            pass_over(relative.string());
            std::error_code ec;
            std::string why;
            if (earlier == relative)
                why = "a hard link to itself";
            else if (!safe_relative(earlier) || !fs::is_regular_file(fs::symlink_status(into / earlier, ec)))
                why = "a hard link to " + shown(target) + ", which the archive does not hold before it";
            else {
                count(la_ssize_t(fs::file_size(into / earlier)), relative.string());
                fs::create_directories((into / relative).parent_path(), ec);
                fs::remove(into / relative, ec);
                if (!fs::copy_file(into / earlier, into / relative, ec))  // a folder in its place, a file in its path
                    why = "a hard link to " + shown(target) + " that cannot be made there";
            }
            if (!why.empty())
                note(relative.string(), why);
            continue;
        }
        if (archive_entry_filetype(entry) != AE_IFREG) {  // links, devices: not what a submission is made of
            pass_over(relative.string());
            note(relative.string(), archive_entry_filetype(entry) == AE_IFLNK ? "a symbolic link" : "not a file");
            continue;
        }
        if (!written_files.insert(relative).second)
            note(relative.string(), "given twice in the archive: the last one is taken");
        fs::create_directories((into / relative).parent_path());
        std::ofstream out(into / relative, std::ios::binary);
        for (la_ssize_t n; (n = archive_read_data(reader.get(), buffer, sizeof buffer)) != 0;) {
            count(n, relative.string());
            out.write(buffer, n);
        }
        if (!out)
            throw std::runtime_error(name + ": cannot write " + shown(relative.string()));
    }
    if (unlisted)
        passed_over.push_back("and " + std::to_string(unlisted) + " more");
    return passed_over;
}

}  // namespace grader
