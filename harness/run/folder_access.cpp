#include "folder_access.hpp"

#include "files/inside_folder.hpp"

#include <algorithm>
#include <stdexcept>

namespace grader {

namespace fs = std::filesystem;

namespace {

using fs::perms;

struct Closer {
    std::vector<fs::path> public_paths;
    int changed = 0;

    void set(const fs::path& path, perms add, perms remove)
    {
        std::error_code ec;
        perms const before = fs::symlink_status(path, ec).permissions();
        perms const after = (before | add) & ~remove;
        if (ec || after == before)
            return;
        fs::permissions(path, after, fs::perm_options::replace, ec);
        if (ec)
            throw std::runtime_error("cannot change the permissions of " + path.string() + ": " + ec.message());
        ++changed;
    }

    void open(const fs::path& path)
    {
        std::error_code ec;
        auto const open_one = [&](const fs::path& p) {
            if (fs::is_symlink(p, ec))
                return;
            bool const folder = fs::is_directory(p, ec);
            bool const program = (fs::status(p, ec).permissions() & perms::owner_exec) != perms::none;
            set(p, perms::others_read | (folder || program ? perms::others_exec : perms::none), perms::others_write);
        };
        open_one(path);
        if (fs::is_directory(path, ec) && !fs::is_symlink(path, ec))
            for (auto const& entry : fs::recursive_directory_iterator(path, ec))
                open_one(entry.path());
    }

    void close(const fs::path& path)
    {
        std::error_code ec;
        if (fs::is_symlink(path, ec))
            return;
        if (std::find(public_paths.begin(), public_paths.end(), path) != public_paths.end())
            return open(path);
        bool const leads_to_public = std::any_of(public_paths.begin(), public_paths.end(),
                                                 [&](const fs::path& p) { return inside_folder(p, path); });
        if (!leads_to_public)
            return set(path, perms::none, perms::others_all);
        set(path, perms::others_exec, perms::others_read | perms::others_write);  // passed through, not listed
        for (auto const& entry : fs::directory_iterator(path, ec))
            close(entry.path());
    }
};

}  // namespace

void check_reachable_by_others(const std::vector<fs::path>& paths, const std::string& what, const std::string& advice)
{
    std::error_code ec;
    for (fs::path const& path : paths)
        for (fs::path above = fs::weakly_canonical(path, ec).parent_path(); !above.empty() && above != above.root_path();
             above = above.parent_path())
            if ((fs::status(above, ec).permissions() & perms::others_exec) == perms::none)
                throw std::runtime_error(what + " " + path.string() + " cannot be reached by the sandbox's users: " +
                                         above.string() + " may not be passed through by other users (chmod o+x " +
                                         above.string() + advice + ")");
}

std::vector<std::string> close_to_other_users(const fs::path& folder, const std::vector<fs::path>& public_paths)
{
    std::error_code ec;
    fs::path const top = fs::weakly_canonical(folder, ec);
    if (ec || !fs::is_directory(top))
        return {};
    Closer closer;
    for (fs::path const& path : public_paths)
        if (fs::path const p = fs::weakly_canonical(path, ec); !ec && inside_folder(p, top) && fs::exists(p))
            closer.public_paths.push_back(p);
    closer.close(top);

    check_reachable_by_others(closer.public_paths);
    if (closer.changed == 0)
        return {};
    return {"closed " + top.string() + " to other users but for the harness's public files (" +
            std::to_string(closer.changed) + " permissions changed)"};
}

}  // namespace grader
