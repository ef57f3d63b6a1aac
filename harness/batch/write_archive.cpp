#include "write_archive.hpp"

#include <archive.h>
#include <archive_entry.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace grader {

namespace fs = std::filesystem;

void write_archive(const fs::path& archive_path, const std::vector<std::pair<std::string, std::string>>& entries,
                   ArchiveFormat format)
{
    std::unique_ptr<archive, int (*)(archive*)> writer(archive_write_new(), archive_write_free);
    if (format == ArchiveFormat::zip) {
        archive_write_set_format_zip(writer.get());
    } else {
        archive_write_set_format_pax_restricted(writer.get());
        archive_write_add_filter_gzip(writer.get());
    }
    if (archive_write_open_filename(writer.get(), archive_path.c_str()) != ARCHIVE_OK)
        throw std::runtime_error("cannot write " + archive_path.string());
    for (auto const& [name, contents] : entries) {
        std::unique_ptr<archive_entry, void (*)(archive_entry*)> entry(archive_entry_new(), archive_entry_free);
        archive_entry_set_pathname(entry.get(), name.c_str());
        archive_entry_set_size(entry.get(), la_int64_t(contents.size()));
        archive_entry_set_filetype(entry.get(), AE_IFREG);
        archive_entry_set_perm(entry.get(), 0644);
        archive_write_header(writer.get(), entry.get());
        archive_write_data(writer.get(), contents.data(), contents.size());
    }
    archive_write_close(writer.get());
}

void write_archive(const fs::path& archive_path, const fs::path& folder, ArchiveFormat format, const std::string& prefix)
{
    std::vector<std::pair<std::string, std::string>> entries;
    for (auto const& entry : fs::recursive_directory_iterator(folder))
        if (entry.is_regular_file())
        {
            std::ifstream in(entry.path(), std::ios::binary);
            std::stringstream contents;
            contents << in.rdbuf();
            entries.emplace_back(prefix + entry.path().lexically_relative(folder).generic_string(), contents.str());
        }
    std::sort(entries.begin(), entries.end());
    write_archive(archive_path, entries, format);
}

}  // namespace grader
