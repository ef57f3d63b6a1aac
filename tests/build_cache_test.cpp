// The build cache (build/build_cache.hpp): what it keeps it hands back whole, only for the same
// inputs byte for byte (a forged entry under another file's fingerprint is passed over), and it
// holds no more than its bound, the least recently used going first.
#include "build/build_cache.hpp"

#include "batch/content_key.hpp"
#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace grader::testing {
namespace {

constexpr char const* harness = "the harness's key";

TEST(BuildCache, HandsBackWhatItKeptForTheSameInputsOnly)
{
    fs::path const folder = fresh_folder("cache");
    BuildCache cache(folder / "builds", harness);
    EXPECT_EQ(fs::status(folder / "builds").permissions() & fs::perms::all, fs::perms::owner_all) << "the grader's alone";
    std::string const object(3000, '\x7f');
    cache.store("object\nbresenham.cpp\nint x = 1;\n", {object, "bresenham.cpp:1: warning: unused\n"});
    std::optional<BuildCache::Made> const found = cache.find("object\nbresenham.cpp\nint x = 1;\n");
    ASSERT_TRUE(found);
    EXPECT_EQ(found->file, object);
    EXPECT_EQ(found->log, "bresenham.cpp:1: warning: unused\n");
    EXPECT_FALSE(cache.find("object\nbresenham.cpp\nint x = 2;\n")) << "one byte differs";
    EXPECT_FALSE(cache.find("object\nscanline.cpp\nint x = 1;\n")) << "another file's name";
    EXPECT_FALSE(BuildCache(folder / "builds", "another harness").find("object\nbresenham.cpp\nint x = 1;\n"))
        << "another compiler, flags or headers";
    fs::remove_all(folder);
}

// A fingerprint that collides (xxHash resists no forgery): the entry stored under the key of a
// student's inputs holds a classmate's. Found by its key, it is refused by its inputs.
TEST(BuildCache, AnEntryUnderAnotherFilesFingerprintIsPassedOver)
{
    fs::path const folder = fresh_folder("cache");
    BuildCache cache(folder, harness);
    std::string const mine = "object\nbresenham.cpp\nmy own bresenham\n", theirs = "object\nbresenham.cpp\na classmate's\n";
    cache.store(theirs, {"their object", ""});
    fs::rename(folder / text_key(std::string(harness) + "\n" + theirs), folder / text_key(std::string(harness) + "\n" + mine));
    EXPECT_FALSE(cache.find(mine)) << "the classmate's object for my inputs";
    EXPECT_FALSE(cache.find(theirs)) << "no longer under its key";
    cache.store(mine, {"my object", ""});  // the forged entry stays, and mine is not kept: compiled each time
    EXPECT_FALSE(cache.find(mine));
    fs::remove_all(folder);
}

TEST(BuildCache, AnEntryMissingAPartOrALinkIsAMiss)
{
    fs::path const folder = fresh_folder("cache");
    BuildCache cache(folder, harness);
    cache.store("a", {"made of a", "log"});
    cache.store("b", {"made of b", "log"});
    fs::path const a = folder / text_key(std::string(harness) + "\na"), b = folder / text_key(std::string(harness) + "\nb");
    ASSERT_TRUE(cache.find("a") && cache.find("b"));
    fs::remove(a / "log");
    EXPECT_FALSE(cache.find("a"));
    fs::remove(b / "file");
    fs::create_symlink(a / "inputs", b / "file");
    EXPECT_FALSE(cache.find("b")) << "read through no link";
    fs::remove_all(folder);
}

// --cache ~ would have been emptied to the bound: a folder of other files is refused, untouched.
TEST(BuildCache, AFolderOfOtherFilesIsNoCacheAndIsLeftAsItIs)
{
    fs::path const folder = fresh_folder("not-a-cache");
    write_file(folder / "notes.txt", "mine\n");
    fs::create_directories(folder / "0123456789abcdef");
    fs::permissions(folder, fs::perms(0755), fs::perm_options::replace);
    EXPECT_THROW(BuildCache(folder, harness, 1), std::runtime_error);
    EXPECT_TRUE(fs::exists(folder / "notes.txt") && fs::exists(folder / "0123456789abcdef"));
    EXPECT_EQ(fs::status(folder).permissions() & fs::perms::all, fs::perms(0755));
    EXPECT_THROW(BuildCache(folder / "notes.txt", harness), std::runtime_error) << "a file";
    GraderRun const refused = run_grader({"grade", "--exercise", "matrices", "--cache", folder.string(), "--sandbox", "auto", "--out", ""});
    EXPECT_EQ(refused.exit_code, 2) << refused.output;
    EXPECT_NE(refused.output.find("--cache: the build cache " + folder.string() + " holds files and is no build cache"),
              std::string::npos) << refused.output;
    fs::remove_all(folder);
}

// 300 KiB entries under a bound of 1 MiB: it never holds more than the bound, the newest stays,
// and an entry used lately outlives those stored after it but not used since.
// Gradings that start at once on a folder that is no cache yet (a batch's first students, the
// suite's gradings at once) all use it: the one that writes the marker second is not refused.
TEST(BuildCache, GradingsStartingAtOnceOnANewFolderAllUseIt)
{
    fs::path const folder = testing::fresh_folder("cache-at-once");
    for (int round = 0; round < 200; ++round) {
        fs::path const cache = folder / ("builds-" + std::to_string(round));
        std::atomic<int> refused{0};
        std::vector<std::thread> gradings;
        for (int k = 0; k < 8; ++k)
            gradings.emplace_back([&] {
                try {
                    BuildCache const opened(cache, "a harness");
                } catch (std::exception const&) {
                    ++refused;
                }
            });
        for (std::thread& t : gradings)
            t.join();
        ASSERT_EQ(refused.load(), 0) << "round " << round;
    }
    fs::remove_all(folder);
}

TEST(BuildCache, HoldsNoMoreThanItsBoundTheLeastRecentlyUsedGoingFirst)
{
    fs::path const folder = fresh_folder("cache");
    BuildCache cache(folder, harness, 1 << 20);
    std::string const program(300 << 10, 'p');
    cache.store("first", {program, ""});
    for (int k = 0; k < 12; ++k) {
        ASSERT_TRUE(cache.find("first")) << "used before each store: the last to go, at " << k;
        cache.store("program " + std::to_string(k), {program, ""});
        EXPECT_LE(cache.bytes_held(), std::uintmax_t(1) << 20) << "after " << k;
        EXPECT_TRUE(cache.find("program " + std::to_string(k)));
    }
    EXPECT_TRUE(cache.find("first"));
    EXPECT_FALSE(cache.find("program 0")) << "the least recently used went";
    EXPECT_FALSE(cache.find("program 8"));
    fs::remove_all(folder);
}

}  // namespace
}  // namespace grader::testing
