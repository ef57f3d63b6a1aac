// A folder of the grader's own under $TMPDIR (or /tmp), removed with what it holds when its owner
// goes, on an exception too; or a folder the user asked to keep (--keep-work), left as it is.
// A grader killed outright (SIGKILL, the kernel short of memory) cannot remove its folder: each
// folder is locked (flock) while its owner lives, and the first folder a process makes with a
// prefix removes the folders of that prefix, of its user, that no process holds and that were
// not changed in the last minute (a folder is locked the moment after it is made) and that hold
// the marker this class leaves in each.
#pragma once

#include <filesystem>
#include <string>

namespace grader {

class TemporaryFolder {
public:
    // A new folder, PREFIX-XXXXXX; throws std::runtime_error naming the folder it could not make.
    explicit TemporaryFolder(const std::string& prefix);
    // The folder `kept`, made if it is missing, and never removed; empty: as above, with prefix.
    TemporaryFolder(const std::string& prefix, const std::filesystem::path& kept);
    ~TemporaryFolder();
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    bool remove_ = true;
    int lock_ = -1;  // the folder, open and locked while it is ours
};

}  // namespace grader
