#include "write_archive.hpp"

#include "files/text_files.hpp"

#include <archive.h>
#include <archive_entry.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace grader {

namespace fs = std::filesystem;

namespace {
std::string error_of(archive* a)
{
    char const* error = archive_error_string(a);
    return error ? error : "unknown error";
}
}  // namespace

void write_archive(const fs::path& archive_path, const std::vector<ArchiveEntry>& entries, ArchiveFormat format)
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
    for (auto const& [name, contents, executable] : entries) {
        std::unique_ptr<::archive_entry, void (*)(::archive_entry*)> entry(archive_entry_new(), archive_entry_free);
        archive_entry_set_pathname(entry.get(), name.c_str());
        archive_entry_set_size(entry.get(), la_int64_t(contents.size()));
        archive_entry_set_filetype(entry.get(), AE_IFREG);
        archive_entry_set_perm(entry.get(), executable ? 0755 : 0644);
        if (archive_write_header(writer.get(), entry.get()) != ARCHIVE_OK ||
            archive_write_data(writer.get(), contents.data(), contents.size()) != la_ssize_t(contents.size()))
            throw std::runtime_error(archive_path.string() + ": cannot write " + name + ": " +
                                     error_of(writer.get()));
    }
    if (archive_write_close(writer.get()) != ARCHIVE_OK)
        throw std::runtime_error("cannot write " + archive_path.string() + ": " + error_of(writer.get()));
}

ArchiveEntry entry_of_file(const fs::path& file, const std::string& name)
{
    bool const executable = (fs::status(file).permissions() & fs::perms::owner_exec) != fs::perms::none;
    return {name, read_text(file), executable};
}

void write_archive(const fs::path& archive_path, const fs::path& folder, ArchiveFormat format, const std::string& prefix)
{
    std::vector<ArchiveEntry> entries;
    for (auto const& entry : fs::recursive_directory_iterator(folder))
        if (entry.is_regular_file())
            entries.push_back(entry_of_file(entry.path(), prefix + entry.path().lexically_relative(folder).generic_string()));
    std::sort(entries.begin(), entries.end(), [](auto const& a, auto const& b) { return a.name < b.name; });
    write_archive(archive_path, entries, format);
}

}  // namespace grader
