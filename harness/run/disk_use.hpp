// The disk that a test program fills where nothing else bounds it: its scratch folder; with a
// user of its own, that user's files in the folders every user may write (run/user_sweep.hpp;
// not under bubblewrap, whose /tmp is its own, of bounded size) and the files the program holds
// (open or mapped) that no folder shows (removed, or made without a name). Read by the run stage ten times a
// second.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

namespace grader {

class DiskUse {
public:
    static constexpr double check_every_seconds = 0.1;  // how often the run stage reads it
    // user: whose files in the shared folders count (none under bubblewrap, whose /tmp is its own)
    DiskUse(std::optional<unsigned> user, std::filesystem::path scratch) : user_(user), scratch_(std::move(scratch))
    {
    }
    bool watching() const { return !scratch_.empty() || user_; }
    // allocated on disk (so that a sparse file counts what it holds), with what the program
    // (that pid, 0 when not known yet) holds unseen, open or mapped
    std::uintmax_t bytes(int program_pid) const;

private:
    std::optional<unsigned> user_;
    std::filesystem::path scratch_;
};

}  // namespace grader
