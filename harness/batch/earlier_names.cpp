#include "earlier_names.hpp"

#include "batch/unpack_archive.hpp"
#include "files/text_files.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <optional>
#include <system_error>

namespace grader {

namespace fs = std::filesystem;

namespace {

// The stem's bytes as taken.json keeps them: a name need not be UTF-8 (a Latin-1 "jos\xe9" from an
// old zip), and JSON's text would replace what is not (red team 38: then no entry matched its own
// name again, and one named with U+FFFD matched another's).
std::optional<std::string> from_hex(const std::string& hex)
{
    if (hex.size() % 2)
        return std::nullopt;
    std::string bytes;
    for (std::size_t k = 0; k < hex.size(); k += 2) {
        unsigned value = 0;
        for (char c : hex.substr(k, 2)) {
            int const digit = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
            if (digit < 0)
                return std::nullopt;
            value = value * 16 + unsigned(digit);
        }
        bytes += char(value);
    }
    return bytes;
}

constexpr char const* replacement = "\xEF\xBF\xBD";  // U+FFFD: where the JSON lost a name's bytes

}  // namespace

std::string submission_stem(const fs::path& entry, bool archive)
{
    return archive ? archive_stem(entry) : entry.filename().string();
}

std::string stem_as_hex(const std::string& stem)
{
    std::string hex;
    for (unsigned char c : stem)
        hex += fmt::format("{:02x}", c);
    return hex;
}

EarlierNames earlier_names(const fs::path& students_folder)
{
    EarlierNames earlier;
    std::map<std::string, fs::file_time_type> written;  // stem -> when the taken.json of its name was written
    std::error_code walking, ec;
    for (fs::directory_iterator it(students_folder, walking); !walking && it != fs::directory_iterator();
         it.increment(walking)) {
        std::string const name = it->path().filename().string();
        if (it->is_symlink(ec) || !it->is_directory(ec)) {  // no student's folder: its name is given to no one
            earlier.source_of[name] = "";
            continue;
        }
        fs::path const taken = it->path() / "taken.json";
        nlohmann::json const json = read_json_or_null(taken);
        if (!json.is_object())
            continue;
        std::optional<std::string> stem;
        if (json.contains("entry") && json["entry"].is_string())
            stem = from_hex(json["entry"].get<std::string>());
        else if (json.contains("source") && json["source"].is_string())  // written before "entry" was
            if (std::string const source = json["source"].get<std::string>(); source.find(replacement) == std::string::npos)
                stem = submission_stem(source, json.contains("archive") && json["archive"].is_boolean() && json["archive"].get<bool>());
        fs::file_time_type const when = fs::last_write_time(taken, ec);
        if (!stem || stem->empty() || ec)
            continue;
        earlier.source_of[name] = *stem;
        if (!earlier.name_of.count(*stem) || when > written[*stem])
            earlier.name_of[*stem] = name, written[*stem] = when;
    }
    return earlier;
}

}  // namespace grader
