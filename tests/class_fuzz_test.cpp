// Classes made at random (from a seed, printed when a run fails): folders and archives with odd
// names (bytes that are not UTF-8, spaces, dashes, names that collide once made safe), files at
// odd depths, archives that are garbage, empty or nested, links out of the class, empty and
// large files. `grader batch` grades what it can and refuses the rest by name: it never crashes,
// every submission gets a row, and nothing outside --out changes (the class, a neighbour folder).
#include "support/grader_fixture.hpp"

#include "batch/write_archive.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

namespace grader::testing {
namespace {

// Every file under a folder, with its size and contents' hash (links by their target): what must
// not change.
std::map<std::string, std::string> snapshot(const fs::path& folder)
{
    std::map<std::string, std::string> files;
    for (auto it = fs::recursive_directory_iterator(folder); it != fs::recursive_directory_iterator(); ++it) {
        std::string const name = it->path().lexically_relative(folder).string();
        if (it->is_symlink())
            files[name] = "-> " + fs::read_symlink(it->path()).string();
        else if (it->is_regular_file())
            files[name] = std::to_string(std::hash<std::string>{}(read_file(it->path())));
        else
            files[name] = "folder";
    }
    return files;
}

std::string pick(std::mt19937& draw, const std::vector<std::string>& from) { return from[draw() % from.size()]; }

// A submission's files: some of the solutions' and the stubs', maybe garbage, under a random prefix.
std::vector<ArchiveEntry> random_files(std::mt19937& draw)
{
    std::vector<ArchiveEntry> entries;
    std::string prefix;
    for (int depth = int(draw() % 4); depth > 0; --depth)
        prefix += pick(draw, {"tp", "my project", "src", "TP-3", "\xe9t\xe9", "a.b"}) + "/";
    for (std::string const file : {"barycentric.cpp", "bresenham.cpp"}) {
        switch (draw() % 5) {
        case 0: break;  // missing
        case 1: entries.push_back({prefix + file, read_file(repository() / "exercises" / file)}); break;
        case 2: entries.push_back({prefix + file, std::string(draw() % 3 ? 0 : 300000, 'x')}); break;  // empty, or large garbage
        default: entries.push_back({prefix + file, read_file(repository() / "solutions" / file)}); break;
        }
    }
    if (draw() % 3 == 0)
        entries.push_back({prefix + "notes.txt", "my notes\n"});
    return entries;
}

class RandomClass : public ::testing::TestWithParam<int> {};

TEST_P(RandomClass, IsGradedOrRefusedByNameAndTouchesNothingElse)
{
    std::mt19937 draw(GetParam());
    fs::path const root = fresh_folder("class-fuzz");
    fs::path const class_folder = root / "class", neighbour = root / "neighbour", out = root / "out";
    fs::create_directories(class_folder);
    fs::create_directories(neighbour);
    write_file(neighbour / "barycentric.cpp", read_file(repository() / "solutions/barycentric.cpp"));
    std::vector<std::string> const names = {"alice", "bob smith", "-carol", "dave.zip", "dup", "dup-2", "\xe9lise",
                                            "b?a", "b_a", "x", std::string(200, 'n'), "=1+1"};
    int submissions = 0;
    for (int k = 0; k < 10; ++k) {
        std::string const name = pick(draw, names) + std::to_string(draw() % 3);
        std::vector<ArchiveEntry> const files = random_files(draw);
        int const kind = int(draw() % 6);
        std::string const extension = kind < 2    ? ""
                                      : kind == 3 ? ".tar.gz"
                                      : kind == 4 ? pick(draw, {".zip", ".tar.gz", ".tgz"})
                                                  : ".zip";
        std::string const entry = name + extension;
        if (fs::exists(class_folder / entry))
            continue;
        try {
            switch (kind) {
            case 0:
            case 1:  // a folder
                for (ArchiveEntry const& f : files) {
                    fs::create_directories((class_folder / entry / f.name).parent_path());
                    write_file(class_folder / entry / f.name, f.contents);
                }
                fs::create_directories(class_folder / entry);
                if (draw() % 3 == 0)  // a link out of the class
                    fs::create_symlink(neighbour / "barycentric.cpp", class_folder / entry / "barycentric.cpp.link");
                break;
            case 2:
                write_archive(class_folder / entry, files, ArchiveFormat::zip);
                break;
            case 3:
                write_archive(class_folder / entry, files, ArchiveFormat::tar_gz);
                break;
            case 4:  // garbage, or nothing, named as an archive
                write_file(class_folder / entry, draw() % 2 ? "" : "PK\x03\x04 not really");
                break;
            default: {  // an archive in an archive
                fs::path const inner = root / "inner.zip";
                write_archive(inner, files, ArchiveFormat::zip);
                write_archive(class_folder / entry, {entry_of_file(inner, "inner.zip")}, ArchiveFormat::zip);
                fs::remove(inner);
                break;
            }
            }
        } catch (std::runtime_error const&) {  // a name libarchive cannot write in this format (not UTF-8 in a tar)
            fs::remove(class_folder / entry);
            continue;
        }
        ++submissions;
    }
    write_file(class_folder / "readme.txt", "not a submission\n");
    auto const class_before = snapshot(class_folder), neighbour_before = snapshot(neighbour);

    GraderRun const run = run_grader({"batch", class_folder.string(), "--out", out.string(), "--exercise", "barycentric",
                                      "--exercise", "bresenham", "--jobs", "2"});
    std::string const seed = "class seed " + std::to_string(GetParam()) + "\n";
    ASSERT_TRUE(run.exit_code == 0 || run.exit_code == 1) << seed << "exit " << run.exit_code << "\n" << run.output;
    for (char const* crash : {"terminate called", "Segmentation", "Aborted", "what():", "internal error", "its grader failed"})
        EXPECT_EQ(run.output.find(crash), std::string::npos) << seed << run.output;
    nlohmann::json const summary = nlohmann::json::parse(read_file(out / "summary.json"));
    EXPECT_EQ(summary["students"].size(), std::size_t(submissions)) << seed << run.output;
    std::set<std::string> students;
    for (auto const& s : summary["students"]) {
        students.insert(s["student"].get<std::string>());
        bool const not_graded = s["failed"].get<bool>() || !s["problem"].get<std::string>().empty();
        if (not_graded)  // refused by name, on the terminal
            EXPECT_NE(run.output.find("not graded: "), std::string::npos) << seed << run.output;
        EXPECT_TRUE(fs::exists(out / "students" / s["student"].get<std::string>() / "index.html")) << seed << s.dump();
    }
    EXPECT_EQ(students.size(), std::size_t(submissions)) << seed << "each its own name\n" << run.output;
    EXPECT_EQ(snapshot(class_folder), class_before) << seed << "the class is only read";
    EXPECT_EQ(snapshot(neighbour), neighbour_before) << seed;
    std::string const csv = read_file(out / "summary.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), submissions + 1)
        << seed << "a row per submission (names with a line's end would add one)";
    fs::remove_all(root);
}

// (40 seeds passed when this was written; seed 2's garbage file of 300 000 'x' crashed the
// grader's compiler-message parser before)
INSTANTIATE_TEST_SUITE_P(Seeds, RandomClass, ::testing::Range(1, 9));

}  // namespace
}  // namespace grader::testing
