#include "submissions.hpp"

#include "batch/unpack_archive.hpp"
#include "catalog/catalog.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

namespace grader {

namespace fs = std::filesystem;

namespace {

constexpr int deepest_root = 4;        // how deep an archive may nest its top folder
constexpr std::size_t ignored_listed = 50;
constexpr int deepest_listed = 16;     // how deep the files not taken are looked for

std::string safe_name(const std::string& name)
{
    std::string safe;
    for (char c : name)
        safe += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '@' ? c : '_';
    return safe.empty() || safe[0] == '.' ? "_" + safe : safe;
}

// What exercises/ has that a student edits: NAME.cpp, shaders/NAME.glsl.
std::vector<std::string> graded_files()
{
    std::set<std::string> files;
    for (ExerciseSpec const& e : catalog())
        for (std::string const& file : e.submitted_files())
            files.insert(file);
    return {files.begin(), files.end()};
}

// A file of the submission itself: not a link, nor under a linked folder (a link could point at
// solutions/, and submissions are taken outside the sandbox).
bool plain_file(const fs::path& root, const std::string& file)
{
    fs::path at = root;
    for (fs::path const& part : fs::path(file)) {
        at /= part;
        if (fs::is_symlink(at))
            return false;
    }
    return fs::is_regular_file(at);
}

// Where `file` is under `root`: in its place, or (a shader) loose beside the .cpp files.
std::optional<fs::path> locate(const fs::path& root, const std::string& file)
{
    if (plain_file(root, file))
        return root / file;
    std::string const loose = fs::path(file).filename().string();
    if (fs::path(file).has_parent_path() && plain_file(root, loose))
        return root / loose;
    return std::nullopt;
}

bool skipped(const fs::path& path)  // what archivers and editors leave behind
{
    std::string const name = path.filename().string();
    return name == "__MACOSX" || name == ".git" || name == ".DS_Store" || name.rfind("._", 0) == 0;
}

// Visits what lies under `base`, `depth` levels down at most, without following links or
// entering what archivers leave behind, until `visit` returns false; a folder that cannot be
// read (its permissions, a name too long) is passed over. Bounded, it holds a bounded number of
// open folders, however deep a submission nests.
template <class Visit>
void walk(const fs::path& base, int depth, Visit visit)
{
    std::error_code ec;
    fs::recursive_directory_iterator it(base, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
        if (skipped(it->path())) {
            it.disable_recursion_pending();
            continue;
        }
        if (it.depth() + 1 >= depth)
            it.disable_recursion_pending();
        if (!visit(*it, it.depth() + 1))
            return;
    }
}

// The folder under `base` holding most graded files; the shallowest of those that tie.
fs::path find_root(const fs::path& base, const std::vector<std::string>& expected)
{
    fs::path best = base;
    std::size_t best_count = 0;
    int best_depth = 0;
    auto consider = [&](const fs::path& folder, int depth) {
        std::size_t const count = std::count_if(expected.begin(), expected.end(),
                                                [&](const std::string& f) { return locate(folder, f).has_value(); });
        if (count > best_count || (count == best_count && count > 0 && depth < best_depth)) {
            best = folder, best_count = count, best_depth = depth;
        }
    };
    consider(base, 0);
    walk(base, deepest_root, [&](const fs::directory_entry& entry, int depth) {
        std::error_code ec;
        if (entry.is_directory(ec) && !entry.is_symlink(ec))
            consider(entry.path(), depth);
        return true;
    });
    return best;
}

// FNV-1a: a short fingerprint of a name's bytes, the same on every machine and in every run.
std::string fingerprint(const std::string& bytes)
{
    std::uint32_t h = 2166136261u;
    for (unsigned char c : bytes)
        h = (h ^ c) * 16777619u;
    return fmt::format("{:08x}", h);
}

// `name` where it is free, else the first free of name-2, name-3...
template <class Free>
std::string first_free(const std::string& name, Free free)
{
    std::string candidate = name;
    for (int k = 2; !free(candidate); ++k)
        candidate = name + "-" + std::to_string(k);
    return candidate;
}

// Submissions whose names come out the same (dup/ and dup.zip, or two names that differ only in
// characters a folder name cannot keep): the one whose name is already its own keeps it, an
// archive takes its whole file name (dup.zip), and any still alike add a fingerprint of their
// original name. A name so made can still be another's (a folder named like a fingerprinted
// name, two fingerprints alike): it then takes the first free "-2", "-3"... Names are given in
// the order of the original names' bytes, those that are already their own first, so no two are
// ever alike. Who came or went since the last run changes none of this: an entry that had a name
// keeps it, and a name that was another's is given to no one else (earlier_names.hpp).
void give_each_its_own_name(std::vector<SubmissionSource>& found, const EarlierNames& earlier)
{
    std::map<std::string, int> count;
    for (SubmissionSource const& s : found)
        ++count[s.student];
    auto const original = [](const SubmissionSource& s) { return s.path.filename().string(); };
    std::vector<SubmissionSource*> order;
    for (SubmissionSource& s : found)
        order.push_back(&s);
    std::sort(order.begin(), order.end(), [&](const SubmissionSource* a, const SubmissionSource* b) {
        bool const a_own = original(*a) == a->student, b_own = original(*b) == b->student;
        return a_own != b_own ? a_own : original(*a) < original(*b);
    });
    std::set<std::string> given;
    std::set<SubmissionSource*> named;
    auto const stem = [](const SubmissionSource& s) { return submission_stem(s.path, s.archive); };
    for (SubmissionSource* s : order) {
        auto const had = earlier.name_of.find(stem(*s));
        if (had != earlier.name_of.end() && given.insert(had->second).second)
            s->student = had->second, named.insert(s);
    }
    auto const free_for = [&](const std::string& name, const SubmissionSource& s) {
        auto const owner = earlier.source_of.find(name);
        return !given.count(name) && (owner == earlier.source_of.end() || owner->second == stem(s));
    };
    for (SubmissionSource* s : order) {
        if (named.count(s))
            continue;
        std::string name = s->student;
        if (count[s->student] > 1 && original(*s) != s->student)
            name = s->archive && !count.count(safe_name(original(*s))) ? safe_name(original(*s))
                                                                      : s->student + "-" + fingerprint(original(*s));
        s->student = first_free(name, [&](const std::string& candidate) { return free_for(candidate, *s); });
        given.insert(s->student);
    }
}

}  // namespace

void keep_clear_of_others(std::vector<SubmissionSource>& mine, const std::vector<SubmissionSource>& everyone,
                          const EarlierNames& earlier)
{
    std::set<std::string> used;
    for (SubmissionSource const& s : everyone)
        used.insert(s.student);
    auto const others = [&](const std::string& name, const SubmissionSource& s) {
        auto const owner = earlier.source_of.find(name);
        return owner != earlier.source_of.end() && owner->second != submission_stem(s.path, s.archive);
    };
    for (SubmissionSource& s : mine)
        if (others(s.student, s)) {
            std::string const own = s.student;  // (taken by another: never free for s)
            s.student = first_free(own, [&](const std::string& c) { return c != own && !used.count(c) && !others(c, s); });
            used.insert(s.student);
        }
}

std::vector<SubmissionSource> find_submissions(const fs::path& class_folder, std::vector<std::string>& ignored,
                                               const EarlierNames& earlier)
{
    if (!fs::is_directory(class_folder))
        throw std::runtime_error(class_folder.string() + ": not a folder");
    std::vector<SubmissionSource> found;
    for (auto const& entry : fs::directory_iterator(class_folder)) {
        std::string const name = entry.path().filename().string();
        if (name.empty() || name[0] == '.' || skipped(entry.path()))
            continue;
        if (entry.is_symlink())  // as within a submission: a link is not followed (red team 38)
            ignored.push_back(name + link_not_followed);
        else if (entry.is_directory())
            found.push_back({safe_name(name), entry.path(), false});
        else if (entry.is_regular_file() && is_archive_name(entry.path()))
            found.push_back({safe_name(archive_stem(entry.path())), entry.path(), true});
        else
            ignored.push_back(name);
    }
    give_each_its_own_name(found, earlier);
    std::sort(found.begin(), found.end(), [](auto const& a, auto const& b) { return a.student < b.student; });
    std::sort(ignored.begin(), ignored.end());
    return found;
}

Taken take_submission(const SubmissionSource& source, const fs::path& unpack_dir, const fs::path& prepared_dir)
{
    Taken taken;
    fs::remove_all(prepared_dir);
    fs::create_directories(prepared_dir);
    fs::path base = source.path;
    if (source.archive) {
        fs::remove_all(unpack_dir);
        fs::create_directories(unpack_dir);
        try {
            taken.passed_over = unpack_archive(source.path, unpack_dir);
        } catch (std::exception const& e) {
            taken.problem = e.what();
            taken.missing = graded_files();
            return taken;
        }
        base = unpack_dir;
    }
    std::vector<std::string> const expected = graded_files();
    fs::path const root = find_root(base, expected);
    taken.root = root.lexically_relative(base).string();
    if (taken.root == ".")
        taken.root.clear();

    std::set<fs::path> used;
    for (std::string const& file : expected) {
        std::optional<fs::path> const at = locate(root, file);
        if (!at) {
            taken.missing.push_back(file);
            continue;
        }
        fs::create_directories((prepared_dir / file).parent_path());
        fs::copy_file(*at, prepared_dir / file, fs::copy_options::overwrite_existing);
        taken.files.push_back({file, at->lexically_relative(base).string()});
        used.insert(*at);
    }
    std::vector<std::string> links;  // (an archive's were passed over as it was unpacked)
    std::size_t links_unlisted = 0;
    walk(base, deepest_listed, [&](const fs::directory_entry& entry, int) {
        std::error_code ec;
        std::string const relative = entry.path().lexically_relative(base).string();
        if (entry.is_symlink(ec))
            links.size() < ignored_listed ? links.push_back(relative + " (a symbolic link)") : void(++links_unlisted);
        else if (entry.is_regular_file(ec) && !used.count(entry.path()))
            taken.ignored.push_back(relative);
        return taken.ignored.size() < ignored_listed;
    });
    std::sort(taken.ignored.begin(), taken.ignored.end());
    std::sort(links.begin(), links.end());
    if (links_unlisted > 0)  // as an archive's list ends (batch/unpack_archive.cpp)
        links.push_back("and " + std::to_string(links_unlisted) + " more");
    taken.passed_over.insert(taken.passed_over.end(), links.begin(), links.end());
    return taken;
}

std::vector<std::string> describe_taken(const SubmissionSource& source, const Taken& taken)
{
    std::vector<std::string> lines;
    if (!taken.problem.empty()) {
        std::string const name = source.path.filename().string() + ": ";
        bool const named = taken.problem.rfind(name, 0) == 0;  // an archive's problems begin with its name
        return {(named ? "" : name) + taken.problem + ": nothing could be graded"};
    }
    std::string const where = taken.root.empty() ? "" : taken.root + "/ in ";
    lines.push_back("Taken from " + where + source.path.filename().string() + ": " + std::to_string(taken.files.size()) +
                    " file" + (taken.files.size() == 1 ? "" : "s"));
    for (TakenFile const& f : taken.files)
        if (f.from != (taken.root.empty() ? f.file : taken.root + "/" + f.file))
            lines.push_back("  " + f.file + " taken from " + f.from);
    if (!taken.missing.empty()) {
        std::string missing;
        for (std::string const& m : taken.missing)
            missing += (missing.empty() ? "" : ", ") + m;
        lines.push_back("Missing (their exercises score 0): " + missing);
    }
    if (!taken.passed_over.empty()) {
        std::string passed;
        for (std::string const& p : taken.passed_over)
            passed += (passed.empty() ? "" : ", ") + p;
        lines.push_back("Not taken (a link is never followed: hand in the file itself): " + passed);
    }
    return lines;
}

}  // namespace grader
