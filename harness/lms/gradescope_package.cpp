#include "gradescope_package.hpp"

#include "batch/write_archive.hpp"

#include <algorithm>

namespace grader {

namespace fs = std::filesystem;

const std::vector<std::string>& grading_files()
{
    static std::vector<std::string> const files = {"CMakeLists.txt", "setup.sh", "harness", "exercises",
                                                   "shaders", "solutions", "reference_images"};
    return files;
}

namespace {

bool hidden(const fs::path& path)
{
    std::string const name = path.filename().string();
    return !name.empty() && name[0] == '.';
}

void add_tree(std::vector<ArchiveEntry>& entries, const fs::path& repository, const std::string& item)
{
    fs::path const top = repository / item;
    if (fs::is_regular_file(top)) {
        entries.push_back(entry_of_file(top, "grader/" + item));
        return;
    }
    if (!fs::is_directory(top))
        throw std::runtime_error(top.string() + " is missing: the package needs it");
    for (auto it = fs::recursive_directory_iterator(top); it != fs::recursive_directory_iterator(); ++it) {
        if (hidden(it->path())) {
            it.disable_recursion_pending();
            continue;
        }
        if (it->is_regular_file())
            entries.push_back(entry_of_file(it->path(), "grader/" + it->path().lexically_relative(repository).generic_string()));
    }
}

}  // namespace

PackageContents write_gradescope_package(const fs::path& repository, const fs::path& rubric, const fs::path& zip)
{
    std::vector<ArchiveEntry> entries;
    for (std::string const script : {"setup.sh", "run_autograder"})
        entries.push_back(entry_of_file(repository / "deploy/gradescope" / script, script));
    for (std::string const& item : grading_files())
        add_tree(entries, repository, item);
    entries.push_back(entry_of_file(rubric, "grader/grader.json"));
    std::sort(entries.begin() + 2, entries.end(), [](auto const& a, auto const& b) { return a.name < b.name; });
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
