#include "text_files.hpp"

#include "files/whole_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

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
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out)
        throw std::runtime_error("cannot write " + path.string());
}

nlohmann::json read_json_or_null(const fs::path& path)
{
    std::optional<std::string> const text = read_whole_file(path);  // none for a folder, a device
    if (!text)
        return nullptr;
    nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    return j.is_discarded() ? nullptr : j;
}

}  // namespace grader
