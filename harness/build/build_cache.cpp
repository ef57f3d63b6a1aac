#include "build_cache.hpp"

#include "batch/content_key.hpp"
#include "files/text_files.hpp"
#include "process/file_lock.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <stdexcept>
#include <chrono>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace grader {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t largest_file = std::size_t(64) << 20;  // more than any object or test program (32 MiB each)
constexpr char const* inputs_name = "inputs";
constexpr char const* file_name = "file";
constexpr char const* log_name = "log";
constexpr char const* marker_name = ".grader-build-cache";

// An entry's name: a fingerprint, 16 hexadecimal digits (anything else in the folder is not one).
bool is_entry_name(const std::string& name)
{
    return name.size() == 16 && std::all_of(name.begin(), name.end(), [](char c) { return std::isxdigit((unsigned char)c); });
}

// A regular file's bytes, through no link, when it holds at most `cap` bytes.
std::optional<std::string> read_capped(const fs::path& path, std::size_t cap)
{
    bool whole = false;
    std::optional<std::string> text = read_start(path, cap, &whole);
    return whole ? text : std::nullopt;
}

bool write_new(const fs::path& path, const std::string& bytes)
{
    int const fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    bool written = fd >= 0;
    for (std::size_t at = 0; written && at < bytes.size();) {
        ssize_t const n = write(fd, bytes.data() + at, bytes.size() - at);
        written = n > 0;
        at += written ? std::size_t(n) : 0;
    }
    return fd >= 0 && close(fd) == 0 && written;
}

// An entry's folder taken out of sight (renamed) before it is removed: a lookup finds it whole or not at all.
void remove_entry(const fs::path& entry)
{
    static std::atomic<unsigned> counter{0};
    fs::path const gone = entry.parent_path() / (".gone-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    std::error_code ec;
    fs::rename(entry, gone, ec);
    fs::remove_all(ec ? entry : gone, ec);
}

struct Entry {
    fs::path path;
    std::uintmax_t bytes = 0;
    fs::file_time_type used;
};

}  // namespace

BuildCache::BuildCache(fs::path folder, std::string harness, std::uintmax_t max_bytes)
    : folder_(std::move(folder)), harness_(std::move(harness)), max_bytes_(max_bytes)
{
    std::error_code ec;
    fs::create_directories(folder_, ec);
    if (!fs::is_directory(folder_, ec))
        throw std::runtime_error("the build cache " + folder_.string() + " is not a folder and cannot be made one");
    fs::path const marker = folder_ / marker_name;
    // a folder of other files is never made the grader's alone, nor emptied to the bound (--cache ~).
    // Gradings that start on a new folder at once: the marker is the first file any of them
    // writes, and one that finds it there when its own check or write fails goes on (seen in the
    // suite: "cannot be written" for the grading that came second)
    if (!fs::exists(marker, ec)) {
        bool const empty = fs::is_empty(folder_, ec);
        if (!(empty && write_new(marker, "a build cache of the CSC-43043-EP grader's\n")) && !fs::exists(marker, ec))
            throw std::runtime_error("the build cache " + folder_.string() +
                                     (empty ? " cannot be written" : " holds files and is no build cache: give an empty or a new folder"));
    }
    fs::permissions(folder_, fs::perms::owner_all, fs::perm_options::replace);  // the grader's alone
}

fs::path BuildCache::entry_of(const std::string& whole_inputs) const { return folder_ / text_key(whole_inputs); }

std::optional<BuildCache::Made> BuildCache::find(const std::string& rest) const
{
    std::string const inputs = harness_ + "\n" + rest;
    fs::path const entry = entry_of(inputs);
    std::optional<std::string> const stored = read_capped(entry / inputs_name, inputs.size());
    if (!stored || *stored != inputs)  // another file's inputs under the same fingerprint: not this one's
        return std::nullopt;
    std::optional<std::string> file = read_capped(entry / file_name, largest_file);
    std::optional<std::string> log = read_capped(entry / log_name, largest_file);
    if (!file || !log)
        return std::nullopt;
    std::error_code ec;
    fs::last_write_time(entry, fs::file_time_type::clock::now(), ec);  // used now: the last to go
    return Made{std::move(*file), std::move(*log)};
}

void BuildCache::store(const std::string& rest, const Made& made)
{
    std::string const inputs = harness_ + "\n" + rest;
    fs::path const entry = entry_of(inputs);
    std::error_code ec;
    if (fs::exists(entry, ec))  // stored by a grader beside this one (or another file's: it stays)
        return;
    static std::atomic<unsigned> counter{0};
    fs::path const fresh = folder_ / (".new-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    if (!fs::create_directory(fresh, ec))
        return;
    bool const written = write_new(fresh / inputs_name, inputs) && write_new(fresh / file_name, made.file) &&
                         write_new(fresh / log_name, made.log);
    if (!written || rename(fresh.c_str(), entry.c_str()) != 0)
        fs::remove_all(fresh, ec);
    else  // stored now, by the clock find() marks its uses with: the folder's own time is the kernel's
        fs::last_write_time(entry, fs::file_time_type::clock::now(), ec);  // coarser one, up to a tick behind
    keep_within_bound();
}

std::uintmax_t BuildCache::bytes_held() const
{
    std::uintmax_t total = 0;
    std::error_code ec;
    for (auto const& entry : fs::directory_iterator(folder_, ec))
        if (is_entry_name(entry.path().filename().string()))
            for (auto const& file : fs::directory_iterator(entry.path(), ec))
                total += file.is_regular_file(ec) ? file.file_size(ec) : 0;
    return total;
}

// Past its bound, the least recently used entries go until it holds three quarters of it; what a
// grader that was stopped left half written goes after an hour. One grader at a time (a lock).
void BuildCache::keep_within_bound()
{
    std::error_code ec;
    FileLock const alone(folder_ / ".lock");
    std::vector<Entry> entries;
    std::uintmax_t total = 0;
    auto const an_hour_ago = fs::file_time_type::clock::now() - std::chrono::hours(1);
    for (auto const& item : fs::directory_iterator(folder_, ec)) {
        std::string const name = item.path().filename().string();
        if ((name.rfind(".new-", 0) == 0 || name.rfind(".gone-", 0) == 0) && item.last_write_time(ec) < an_hour_ago)
            fs::remove_all(item.path(), ec);
        if (!is_entry_name(name))
            continue;
        Entry e{item.path(), 0, item.last_write_time(ec)};
        for (auto const& file : fs::directory_iterator(item.path(), ec))
            e.bytes += file.is_regular_file(ec) ? file.file_size(ec) : 0;
        total += e.bytes;
        entries.push_back(e);
    }
    if (total <= max_bytes_)
        return;
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.used < b.used; });
    for (Entry const& e : entries) {
        if (total <= max_bytes_ / 4 * 3)
            break;
        remove_entry(e.path);
        total -= e.bytes;
    }
}

}  // namespace grader
