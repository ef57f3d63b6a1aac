#include "gradescope_package.hpp"

#include "batch/write_archive.hpp"
#include "lms/grading_files.hpp"

namespace grader {

namespace fs = std::filesystem;

PackageContents write_gradescope_package(const fs::path& repository, const fs::path& rubric, const fs::path& zip)
{
    std::vector<ArchiveEntry> entries;
    for (std::string const script : {"setup.sh", "run_autograder"})
        entries.push_back(entry_of_file(repository / "deploy/gradescope" / script, script));
    for (std::string const& file : grading_files(repository, true))
        entries.push_back(entry_of_file(repository / file, "grader/" + file));
    entries.push_back(entry_of_file(rubric, "grader/grader.json"));
    if (zip.has_parent_path())
        fs::create_directories(zip.parent_path());
    write_archive(zip, entries, ArchiveFormat::zip);
    PackageContents contents;
    contents.files = entries.size();
    for (ArchiveEntry const& e : entries)
        contents.bytes += e.contents.size();
    return contents;
}

}  // namespace grader
