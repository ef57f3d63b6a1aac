// The disk that a test program fills where bubblewrap does not bound it (its /tmp is then a
// memory file system of bounded size): its scratch folder, and with a user of its own, that
// user's files in the folders every user may write (run/user_sweep.hpp). Read by the run stage
// ten times a second.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

namespace grader {

class DiskUse {
public:
    DiskUse(std::optional<unsigned> user, std::filesystem::path scratch)
        : user_(user), scratch_(std::move(scratch))
    {
    }
    bool watching() const { return !scratch_.empty() || user_; }
    std::uintmax_t bytes() const;  // allocated on disk, so that a sparse file counts what it holds

private:
    std::optional<unsigned> user_;
    std::filesystem::path scratch_;
};

}  // namespace grader
