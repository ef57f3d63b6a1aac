// Without bubblewrap (Isolation::users) a confined process sees the host's file system, and may
// read what its permissions let every user read. So the grader's own folders (its checkout, its
// build, a class and its reports) are closed to other users, but for the harness's public files,
// which stay readable along their paths: an allow-list made of permissions. Root only.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

// Closes `folder` to other users but for the public paths inside it (and the folders that lead to
// them, which others may pass through but not list). Returns what it changed, for the report;
// throws std::runtime_error when a public path cannot be reached by others (a parent folder that
// others may not pass through).
std::vector<std::string> close_to_other_users(const std::filesystem::path& folder,
                                              const std::vector<std::filesystem::path>& public_paths);

// Throws std::runtime_error naming the folder when another user could not pass through every
// folder above these paths (a checkout under /root, say): a confined process as a user of its own
// could not reach them. `what` names them in the message; `advice` follows it (work_folder_advice).
void check_reachable_by_others(const std::vector<std::filesystem::path>& paths,
                               const std::string& what = "the harness's public file", const std::string& advice = "");

inline constexpr char const* work_folder_advice =
    ", or grade with TMPDIR, and --keep-work if given, in a folder every user may pass through, such as /tmp";

}  // namespace grader
