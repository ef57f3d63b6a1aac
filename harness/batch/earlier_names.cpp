#include "earlier_names.hpp"

#include "batch/unpack_archive.hpp"
#include "files/text_files.hpp"

#include <nlohmann/json.hpp>

#include <system_error>

namespace grader {

namespace fs = std::filesystem;

std::string submission_stem(const fs::path& entry, bool archive)
{
    return archive ? archive_stem(entry) : entry.filename().string();
}

EarlierNames earlier_names(const fs::path& students_folder)
{
    EarlierNames earlier;
    std::map<std::string, fs::file_time_type> written;  // entry -> when the taken.json of its name was written
    std::error_code walking, ec;
    for (fs::directory_iterator it(students_folder, walking); !walking && it != fs::directory_iterator();
         it.increment(walking)) {
        if (!it->is_directory(ec) || it->is_symlink(ec))
            continue;
        fs::path const taken = it->path() / "taken.json";
        nlohmann::json const json = read_json_or_null(taken);
        if (!json.is_object() || !json.contains("source") || !json["source"].is_string())
            continue;
        bool const archive = json.contains("archive") && json["archive"].is_boolean() && json["archive"].get<bool>();
        std::string const entry = submission_stem(fs::path(json["source"].get<std::string>()), archive);
        std::string const name = it->path().filename().string();
        fs::file_time_type const when = fs::last_write_time(taken, ec);
        if (entry.empty() || ec)
            continue;
        earlier.source_of[name] = entry;
        if (!earlier.name_of.count(entry) || when > written[entry])
            earlier.name_of[entry] = name, written[entry] = when;
    }
    return earlier;
}

}  // namespace grader
