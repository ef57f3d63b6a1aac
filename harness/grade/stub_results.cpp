#include "stub_results.hpp"

#include "report/report_json.hpp"
#include "report/reports.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <random>

#include <unistd.h>

namespace grader {

namespace fs = std::filesystem;

namespace {

// An input key is hexadecimal (batch/content_key.hpp): a name for a folder, nothing else.
bool is_a_key(const std::string& key)
{
    return !key.empty() && key.size() <= 64 &&
           std::all_of(key.begin(), key.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

bool is_a_folder(const fs::path& path)
{
    std::error_code ec;
    return fs::is_directory(fs::symlink_status(path, ec));
}

}  // namespace

std::optional<ExerciseResult> stored_stub_results(const fs::path& folder, const std::string& exercise,
                                                  const std::string& input_key)
{
    fs::path const entry = folder / input_key;
    if (!is_a_key(input_key) || !is_a_folder(entry))
        return std::nullopt;
    std::optional<ExerciseResult> found;
    try {
        std::error_code ec;
        if (fs::is_regular_file(fs::symlink_status(entry / "report.json", ec)))
            if (std::optional<Report> stored = read_report(entry / "report.json"))
                for (ExerciseResult& results : stored->exercises)
                    if (results.name == exercise && results.input_key == input_key && stored->exercises.size() == 1)
                        found = std::move(results);
    } catch (std::exception const&) {  // JsonShapeError, an unreadable file: as if none
    }
    if (found) {
        point_at_images(*found, entry / "images");
        if (!is_a_folder(entry / "images") || !is_a_folder(entry / "images" / exercise) || !has_its_images(*found))
            found.reset();
    }
    if (!found) {  // a cache only saves time: what does not read back goes, and the exercise is graded
        std::error_code ignored;
        fs::remove_all(entry, ignored);
        return std::nullopt;
    }
    found->kept = true;
    found->kept_from_the_class = true;
    return found;
}

namespace {

// What a grading killed as it stored left (a batch's timeout): its folder, after an hour.
void remove_what_was_left(const fs::path& folder)
{
    std::error_code ec;
    auto const hour_ago = fs::file_time_type::clock::now() - std::chrono::hours(1);
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code ignored;
        if (it->path().filename().string().rfind(".new-", 0) == 0 && fs::last_write_time(it->path(), ignored) < hour_ago)
            fs::remove_all(it->path(), ignored);
    }
}

}  // namespace

void store_stub_results(const fs::path& folder, const ExerciseResult& results, const PngFiles& png)
{
    fs::path const entry = folder / results.input_key;
    if (!is_a_key(results.input_key) || is_a_folder(entry))
        return;
    remove_what_was_left(folder);
    std::random_device entropy;
    fs::path const made = folder / (".new-" + results.input_key + "-" + std::to_string(getpid()) + "-" + std::to_string(entropy()));
    try {
        fs::create_directories(made / "images" / results.name);
        Report report;
        report.exercises.push_back(results);
        write_render_images(report, png, made / "images");
        write_report(report, made / "report.json");
        std::error_code ec;
        fs::rename(made, entry, ec);  // whole or not at all; another's stored first: theirs stays
    } catch (std::exception const&) {  // a cache only saves time
    }
    std::error_code ignored;
    fs::remove_all(made, ignored);
}

}  // namespace grader
