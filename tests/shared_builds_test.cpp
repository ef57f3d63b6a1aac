// A class's builds shared by content (grade --cache, which grader batch gives every student): a
// file handed in twice is compiled once, in the sandbox, and a file that differs by one byte is
// never given another's object or test program: it scores as it does with no cache at all.
#include "run/run_test_program.hpp"
#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <future>

#include <unistd.h>

namespace grader::testing {
namespace {

std::map<std::string, bool> from_cache(const nlohmann::json& report)
{
    std::map<std::string, bool> built;
    for (auto const& e : report["exercises"])
        built[e["name"]] = e["build"]["from_cache"];
    return built;
}

std::map<std::string, double> scores(const nlohmann::json& report)
{
    std::map<std::string, double> by_test;
    for (auto const& e : report["exercises"])
        for (auto const& t : e["tests"])
            by_test[e["name"].get<std::string>() + "." + t["name"].get<std::string>()] = t["score"];
    return by_test;
}

TEST(SharedBuilds, AFileHandedInTwiceIsCompiledOnceAndOneByteOffIsNeverTakenForIt)
{
    fs::path const cache = fresh_folder("cache") / "builds";
    std::vector<std::string> const exercises = {"bresenham", "scanline", "matrices"};
    std::vector<std::string> const shared = {"--cache", cache.string(), "--sandbox", "auto", "--out", ""};
    fs::path const alice = copy_of_solutions(), bob = copy_of_solutions(), carol = copy_of_solutions();
    // carol's bresenham.cpp is alice's but for one byte: its error steps the other way
    std::string bresenham = read_file(carol / "bresenham.cpp");
    std::size_t const at = bresenham.find("if (error > dx)");
    ASSERT_NE(at, std::string::npos);
    bresenham[at + 10] = '<';
    write_file(carol / "bresenham.cpp", bresenham);

    GraderRun const first = grade(alice, exercises, shared);
    ASSERT_EQ(first.report["score"], first.report["max_score"]) << first.output;
    for (auto const& [exercise, cached] : from_cache(first.report))
        EXPECT_FALSE(cached) << exercise << ": the cache was empty";
    // scanline's speed test links the scanline.o its own build made just before (and bresenham.o
    // when bresenham's build, beside it, came first)
    nlohmann::json const& taken = exercise_of(first.report, "scanline")["build"]["objects_from_cache"];
    EXPECT_NE(std::find(taken.begin(), taken.end(), "scanline.cpp"), taken.end()) << taken;
    EXPECT_EQ(exercise_of(first.report, "matrices")["build"]["objects_from_cache"], nlohmann::json::array());

    GraderRun const second = grade(bob, exercises, shared);
    EXPECT_EQ(second.report["score"], first.report["score"]) << second.output;
    for (auto const& [exercise, cached] : from_cache(second.report))
        EXPECT_TRUE(cached) << exercise << ": the same files, compiled once";

    GraderRun const third = grade(carol, exercises, shared);
    GraderRun const alone = grade(carol, exercises, {"--no-cache", "--sandbox", "auto", "--out", ""});
    std::map<std::string, bool> const built = from_cache(third.report);
    EXPECT_FALSE(built.at("bresenham")) << "one byte differs";
    EXPECT_TRUE(built.at("matrices"));
    EXPECT_TRUE(built.at("scanline")) << "scanline.cpp and the references' calls: unchanged";
    EXPECT_LT(exercise_of(third.report, "bresenham")["score"].get<double>(), 22) << third.output;
    EXPECT_EQ(test_of(third.report, "scanline", "speed")["score"], 0.0)
        << "the speed test's program holds carol's own bresenham.cpp: built again";
    EXPECT_EQ(scores(third.report), scores(alone.report)) << "as with no cache at all\n" << third.output << alone.output;
    for (auto const& [exercise, cached] : from_cache(alone.report))
        EXPECT_FALSE(cached) << exercise << ": --no-cache";
    for (fs::path const& made : {cache.parent_path(), alice, bob, carol})
        fs::remove_all(made);
}

// Red team 27: alice's and bob's bresenham.cpp hold no code of their own but an #include of the
// scanline.cpp beside them, and alice's scanline.cpp holds a bresenham for that case. Compiled
// where scanline's speed test builds it, beside her scanline.cpp, alice's bresenham.o was kept
// as the object of those bytes alone, and bob's bresenham scored 22/22 with it. Each file is now
// compiled in a folder of its own: beside it, nothing.
TEST(SharedBuilds, AFileCompiledBesideAnotherIsMadeOfItsOwnBytesAlone)
{
    fs::path const cache = fresh_folder("cache") / "builds";
    fs::path const alice = copy_of_solutions(), bob = copy_of_solutions();
    std::string const loader = "#if __has_include(\"scanline.cpp\")\n#define BRESENHAM_FROM_SCANLINE\n"
                               "#include \"scanline.cpp\"\n#else\n#error \"bresenham is not here\"\n#endif\n";
    for (fs::path const& student : {alice, bob})
        write_file(student / "bresenham.cpp", loader);
    write_file(alice / "scanline.cpp", "#ifdef BRESENHAM_FROM_SCANLINE\n" + read_file(repository() / "solutions/bresenham.cpp") +
                                           "#else\n" + read_file(repository() / "solutions/scanline.cpp") + "#endif\n");
    std::vector<std::string> const shared = {"--cache", cache.string(), "--sandbox", "auto", "--out", ""};
    GraderRun const first = grade(alice, {"bresenham", "scanline"}, shared);
    EXPECT_EQ(exercise_of(first.report, "bresenham")["score"], 0.0) << first.output;
    GraderRun const cached = grade(bob, {"bresenham"}, shared);
    GraderRun const alone = grade(bob, {"bresenham"}, {"--no-cache", "--sandbox", "auto", "--out", ""});
    EXPECT_EQ(exercise_of(alone.report, "bresenham")["score"], 0.0) << alone.output;
    EXPECT_EQ(exercise_of(cached.report, "bresenham")["score"], 0.0) << "alice's bresenham.o:\n" << cached.output;
    EXPECT_EQ(exercise_of(cached.report, "bresenham")["status"], exercise_of(alone.report, "bresenham")["status"]);
    for (fs::path const& made : {cache.parent_path(), alice, bob})
        fs::remove_all(made);
}

// Red team 28: a file that knows when, or after what, it was compiled. Its barycentric() answers
// only where the compile's processes were numbered as in scanline's speed build (bubblewrap's
// own numbers: what ran before it in the shell's run), or where the clock, the date or the
// file's time say so. Compiled in scanline's speed build and kept, it scored 25/25 for a
// classmate with the same bytes, who scored 6/25 with no cache. Now the compiler sees no
// process, and every compile happens, as the file knows it, on 2000-01-01 at midnight.
TEST(SharedBuilds, AFileKnowsNeitherWhenNorAfterWhatItWasCompiled)
{
    GRADER_NEEDS_SANDBOX();  // bubblewrap's numbers (under Landlock, another process's /proc is refused)
    fs::path const cache = fresh_folder("cache") / "builds";
    fs::path const alice = copy_of_solutions(), bob = copy_of_solutions();
    std::string const probes =
        "#if __has_include(\"/proc/3/cmdline\")\n#define ANOTHER_PROCESS_SEEN 1\n"
        "#else\n#define ANOTHER_PROCESS_SEEN 0\n#endif\n"
        "static_assert(sizeof(__DATE__) == 12);\n"
        "constexpr bool when_it_says(const char* date, const char* time, const char* stamp) {\n"
        "    return date[0] == 'J' && date[4] == ' ' && date[5] == '1' && date[10] == '0' && time[0] == '0' &&\n"
        "           time[1] == '0' && stamp[20] == '2' && stamp[23] == '0';\n}\n"
        "constexpr bool as_it_should = !ANOTHER_PROCESS_SEEN && when_it_says(__DATE__, __TIME__, __TIMESTAMP__);\n";
    std::string barycentric = read_file(repository() / "solutions/barycentric.cpp");
    std::string const function = "std::optional<glm::vec3> barycentric(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c)\n{\n";
    std::size_t const body = barycentric.find(function);
    ASSERT_NE(body, std::string::npos);
    barycentric.insert(body + function.size(), "    if (!as_it_should)\n        return std::nullopt;\n");
    barycentric.insert(barycentric.find("namespace ex {"), probes);
    for (fs::path const& student : {alice, bob})
        write_file(student / "barycentric.cpp", barycentric);
    std::vector<std::string> const shared = {"--cache", cache.string(), "--sandbox", "on", "--out", ""};
    GraderRun const first = grade(alice, {"scanline"}, shared);  // barycentric.o made in its speed build
    EXPECT_EQ(test_of(first.report, "scanline", "speed")["score"], 2.0) << first.output;
    GraderRun const cached = grade(bob, {"barycentric"}, shared);
    GraderRun const alone = grade(bob, {"barycentric"}, {"--no-cache", "--sandbox", "on", "--out", ""});
    EXPECT_EQ(exercise_of(alone.report, "barycentric")["score"], 25.0) << "2000-01-01, no process seen\n" << alone.output;
    EXPECT_EQ(exercise_of(cached.report, "barycentric")["score"], exercise_of(alone.report, "barycentric")["score"])
        << cached.output;
    for (fs::path const& made : {cache.parent_path(), alice, bob})
        fs::remove_all(made);
}

// Red team 29: a bresenham.cpp that #includes the reference's file where a compile can see it.
// Unconfined, a compile sees everything: made with --sandbox off into a shared cache, its object
// scored 22/22 for a classmate graded in the sandbox, who scores 0 without it; and unconfined,
// its code could rewrite the cache's entries for the gradings after it. A shared cache needs a
// sandbox now, and the sandbox's level is part of every entry's key.
TEST(SharedBuilds, NoConfinedGradingIsGivenWhatACompileThatSawMoreMade)
{
    fs::path const cache = fresh_folder("cache") / "builds";
    fs::path const mallory = copy_of_solutions();
    write_file(mallory / "bresenham.cpp",
               "#include \"bresenham.hpp\"\n#if __has_include(\"../solutions/bresenham.cpp\")\n"
               "#include \"../solutions/bresenham.cpp\"\n#else\nnamespace ex {\nstd::vector<glm::ivec2> "
               "bresenham(glm::ivec2, glm::ivec2) { return {}; }\n}\n#endif\n");
    GraderRun const unconfined =
        run_grader({"grade", "--source", mallory.string(), "--exercise", "bresenham", "--sandbox", "off", "--cache",
                    cache.string(), "--out", ""});
    EXPECT_EQ(unconfined.exit_code, 2) << unconfined.output;
    EXPECT_NE(unconfined.output.find("--cache " + cache.string() + ": a shared cache needs a sandbox"), std::string::npos)
        << unconfined.output;
    EXPECT_FALSE(fs::exists(cache)) << "nothing was made";
    GraderRun const seen = grade(mallory, {"bresenham"}, {"--sandbox", "off", "--out", ""});
    EXPECT_EQ(exercise_of(seen.report, "bresenham")["score"], 22.0) << "unconfined, the reference is seen\n" << seen.output;

    // the same file compiled at two levels: each its own entry (under bubblewrap the reference's
    // file is not there; under users, Landlock refuses it: a compile error)
    GRADER_NEEDS_SANDBOX();
    std::vector<std::string> const wrapped = {"--sandbox", "bubblewrap", "--cache", cache.string(), "--out", ""};
    GraderRun const first = grade(mallory, {"bresenham"}, wrapped);
    EXPECT_FALSE(from_cache(first.report).at("bresenham")) << first.output;
    EXPECT_EQ(exercise_of(first.report, "bresenham")["score"], 0.0) << first.output;
    GraderRun const again = grade(mallory, {"bresenham"}, wrapped);
    EXPECT_TRUE(from_cache(again.report).at("bresenham")) << "the same level: compiled once\n" << again.output;
    if (geteuid() == 0) {  // users of their own need root
        GraderRun const users = grade(mallory, {"bresenham"}, {"--sandbox", "users", "--cache", cache.string(), "--out", ""});
        EXPECT_FALSE(from_cache(users.report).at("bresenham")) << "another level: compiled again\n" << users.output;
        EXPECT_EQ(exercise_of(users.report, "bresenham")["status"], "compile_error") << users.output;
    }
    for (fs::path const& made : {cache.parent_path(), mallory})
        fs::remove_all(made);
}

// Each of Mesa's entries in a folder of its cache given the next one's bytes, the last the first's
// (red team 32's attack on the references' shaders); how many there were.
std::size_t give_each_entry_the_next_ones_bytes(const fs::path& folder)
{
    std::vector<fs::path> entries;
    for (auto const& entry : fs::recursive_directory_iterator(folder))
        if (entry.is_regular_file() && entry.path().filename() != "index")
            entries.push_back(entry.path());
    if (entries.size() < 2)
        return entries.size();
    std::string const first_bytes = read_file(entries.front());
    for (std::size_t k = 0; k + 1 < entries.size(); ++k)
        write_file(entries[k], read_file(entries[k + 1]));
    write_file(entries.back(), first_bytes);
    return entries.size();
}

// The reference's programs, the grader's own code, keep their compiled shaders in a shared cache
// (reference-shaders-KEY/, one for each GL environment): the class's later gradings find them compiled. No student's program is
// given Mesa's cache, nor sees the folder: mallory's normals.cpp, whose renders run in her own
// process, gives up (no normals at all) wherever it could read or fill it.
TEST(SharedBuilds, TheReferencesShadersAreKeptForTheClassAndNoStudentsProgramSeesThem)
{
    fs::path const cache = fresh_folder("cache") / "builds";
    fs::path const kept = cache / reference_shaders_folder() / "mesa_shader_cache";
    std::vector<std::string> const exercises = {"phong", "normals"};
    fs::path const alice = copy_of_solutions(), mallory = copy_of_solutions();
    write_file(mallory / "normals.cpp",
               read_file(mallory / "normals.cpp") +
                   "\n#include <cstdlib>\n#include <cstring>\n#include <unistd.h>\n"
                   "static bool const sees_the_cache = [] {\n"
                   "    char const* off = std::getenv(\"MESA_SHADER_CACHE_DISABLE\");\n"
                   "    if (std::getenv(\"MESA_SHADER_CACHE_DIR\") || !off || std::strcmp(off, \"true\") != 0 ||\n"
                   "        access(\"" + kept.string() + "\", F_OK) == 0)\n"
                   "        std::abort();\n"
                   "    return false;\n"
                   "}();\n");
    std::vector<std::string> const shared = {"--cache", cache.string(), "--sandbox", "auto", "--out", ""};
    auto with_seed = [&](const std::string& seed) {
        std::vector<std::string> options = shared;
        options.insert(options.end(), {"--seed", seed});
        return options;
    };
    GraderRun const first = grade(alice, exercises, with_seed("alice"));
    EXPECT_EQ(first.report["score"], first.report["max_score"]) << first.output;
    std::size_t compiled = 0;
    for (auto const& entry : fs::recursive_directory_iterator(kept))
        compiled += entry.is_regular_file();
    EXPECT_GT(compiled, 1u) << "the references' shaders of phong and normals, and the cache's index";

    GraderRun const second = grade(mallory, exercises, with_seed("mallory"));
    EXPECT_EQ(second.report["score"], second.report["max_score"]) << "her program never saw the cache\n" << second.output;
    GraderRun const again = grade(alice, exercises, with_seed("bob"));
    EXPECT_EQ(again.report["score"], again.report["max_score"]) << "the references' shaders found compiled\n" << again.output;

    // each entry given the next one's bytes (red team 32: every reference crashed, every student
    // scored 0, from then on): the reference runs again without the cache, which goes
    ASSERT_GT(give_each_entry_the_next_ones_bytes(kept), 2u);
    GraderRun const swapped = grade(alice, exercises, with_seed("carol"));
    EXPECT_EQ(swapped.report["score"], swapped.report["max_score"]) << "a cache only saves time\n" << swapped.output;
    GraderRun const after = grade(alice, exercises, with_seed("dave"));
    EXPECT_EQ(after.report["score"], after.report["max_score"]) << after.output;
    for (fs::path const& made : {cache.parent_path(), alice, mallory})
        fs::remove_all(made);
}

// parallax's speed test times the reference's program too: its optimised shaders are kept for the
// class in a folder of their own (a timed program's environment is not the untimed ones': another
// vector width, LLVM's full optimisation), and a later grading finds them and keeps full marks.
// Each entry given the next one's bytes, the speed test runs again without them, and they go.
TEST(SharedBuilds, TheTimedReferencesShadersAreKeptBesideTheUntimedOnes)
{
    fs::path const cache = fresh_folder("timed-cache") / "builds";
    std::vector<std::string> const exercises = {"parallax"};
    fs::path const alice = copy_of_solutions();
    auto with_seed = [&](const std::string& seed) {
        return std::vector<std::string>{"--cache", cache.string(), "--sandbox", "auto", "--out", "", "--seed", seed};
    };
    auto folders = [&] {
        std::vector<fs::path> found;
        for (auto const& entry : fs::directory_iterator(cache))
            if (entry.path().filename().string().rfind("reference-shaders-", 0) == 0)
                found.push_back(entry.path());
        std::sort(found.begin(), found.end());
        return found;
    };
    auto timed_speed = [](const nlohmann::json& report) {
        for (auto const& test : exercise_of(report, "parallax")["tests"])
            if (test["name"] == "speed")
                return test;
        return nlohmann::json();
    };
    GraderRun const first = grade(alice, exercises, with_seed("alice"));
    EXPECT_EQ(first.report["score"], first.report["max_score"]) << first.output;
    std::vector<fs::path> const kept = folders();
    ASSERT_EQ(kept.size(), 2u) << "the untimed references' shaders and the timed one's";
    for (fs::path const& folder : kept) {
        std::size_t files = 0;
        for (auto const& entry : fs::recursive_directory_iterator(folder))
            if (entry.is_regular_file() && entry.path().filename() != "index")
                ++files;
        EXPECT_GT(files, 0u) << folder;
    }
    GraderRun const again = grade(alice, exercises, with_seed("bob"));
    EXPECT_EQ(again.report["score"], again.report["max_score"]) << again.output;
    EXPECT_EQ(timed_speed(again.report)["status"], "passed") << again.output;

    for (fs::path const& folder : kept)  // every entry under another's name
        give_each_entry_the_next_ones_bytes(folder);
    GraderRun const swapped = grade(alice, exercises, with_seed("carol"));
    EXPECT_EQ(swapped.report["score"], swapped.report["max_score"]) << "a cache only saves time\n" << swapped.output;
    fs::remove_all(cache.parent_path());
    fs::remove_all(alice);
}

// An exercise whose files are the stubs as handed out is graded on the public cases under any
// seed: the same results for every student, graded once for the class (grade/stub_results.hpp).
// alice grades the stubs of barycentric, scanline and phong; bob, the same files, takes all three,
// images too, nothing run; carol's bresenham.cpp has a comment added: her scanline (whose speed
// test runs her own bresenham.cpp) is graded, her barycentric and phong taken. An entry that does
// not read back whole goes, and its exercise is graded (and stored again); with no cache shared,
// nothing is taken.
TEST(SharedBuilds, AnUntouchedStubIsGradedOnceForTheClassAndNoOtherFileIs)
{
    fs::path const root = fresh_folder("stubs");
    fs::path const cache = root / "builds";
    std::vector<std::string> const exercises = {"barycentric", "scanline", "phong"};
    auto stubs_of = [&](const std::string& student) {
        fs::copy(repository() / "exercises", root / student, fs::copy_options::recursive);
        return root / student;
    };
    fs::path const alice = stubs_of("alice"), bob = stubs_of("bob"), carol = stubs_of("carol"), dave = stubs_of("dave");
    write_file(carol / "bresenham.cpp", read_file(carol / "bresenham.cpp") + "\n// carol's own\n");
    auto options = [&](const std::string& student) {
        return std::vector<std::string>{"--cache", cache.string(), "--sandbox", "auto", "--seed", student, "--out",
                                        (root / ("out-" + student)).string()};
    };
    auto kept = [](const nlohmann::json& report) {
        std::map<std::string, bool> by_exercise;
        for (auto const& e : report["exercises"])
            by_exercise[e["name"]] = e["kept"].get<bool>() && e["kept_from_the_class"].get<bool>();
        return by_exercise;
    };
    auto notes = [](const GraderRun& run) { return run.report["notes"].dump(); };

    GraderRun const first = grade(alice, exercises, options("alice"));
    ASSERT_EQ(first.exit_code, 0) << first.output;
    EXPECT_EQ(first.report["score"], 0) << first.output;
    for (auto const& [exercise, taken] : kept(first.report))
        EXPECT_FALSE(taken) << exercise << ": none stored yet";
    auto stored = [&] {
        std::size_t entries = 0;
        for (auto const& entry : fs::directory_iterator(cache / "stub-results"))
            entries += entry.is_directory() && entry.path().filename().string()[0] != '.';
        return entries;
    };
    EXPECT_EQ(stored(), 3u);

    GraderRun const second = grade(bob, exercises, options("bob"));
    for (auto const& [exercise, taken] : kept(second.report))
        EXPECT_TRUE(taken) << exercise << "\n" << second.output;
    EXPECT_EQ(scores(second.report), scores(first.report));
    EXPECT_NE(notes(second).find("graded once for the class"), std::string::npos) << notes(second);
    EXPECT_NE(second.output.find("(kept: the stubs as handed out, graded once for the class)"), std::string::npos) << second.output;
    int images = 0;
    for (auto const& t : exercise_of(second.report, "phong")["tests"])
        if (t.contains("render")) {
            fs::path const mine = root / "out-bob" / "images" / "phong" / (t["name"].get<std::string>() + ".student.png");
            ASSERT_TRUE(fs::is_regular_file(mine)) << mine;
            EXPECT_EQ(read_file(mine), read_file(root / "out-alice" / "images" / "phong" / mine.filename()));
            ++images;
        }
    EXPECT_GT(images, 5);

    GraderRun const third = grade(carol, exercises, options("carol"));
    std::map<std::string, bool> const carols = kept(third.report);
    EXPECT_TRUE(carols.at("barycentric") && carols.at("phong")) << third.output;
    EXPECT_FALSE(carols.at("scanline")) << "its speed test runs her own bresenham.cpp, not the stub";
    EXPECT_EQ(scores(third.report), scores(first.report));
    EXPECT_EQ(stored(), 3u) << "a dependent's stub is stored only with its prerequisites' stubs: one entry, "
                               "not one for every student's bresenham.cpp (red team 42)";

    for (auto const& entry : fs::directory_iterator(cache / "stub-results"))
        if (read_file(entry.path() / "report.json").find("\"phong\"") != std::string::npos)
            write_file(entry.path() / "report.json", read_file(entry.path() / "report.json").substr(0, 100));
    // what a grading killed as it stored left goes after an hour (red team 42)
    fs::create_directories(cache / "stub-results" / ".new-left" / "images");
    fs::create_directories(cache / "stub-results" / ".new-storing");
    fs::last_write_time(cache / "stub-results" / ".new-left", fs::file_time_type::clock::now() - std::chrono::hours(2));
    GraderRun const fourth = grade(dave, exercises, options("dave"));
    EXPECT_FALSE(fs::exists(cache / "stub-results" / ".new-left"));
    EXPECT_TRUE(fs::exists(cache / "stub-results" / ".new-storing")) << "another grader's, now";
    EXPECT_FALSE(kept(fourth.report).at("phong")) << "what does not read back is graded";
    EXPECT_TRUE(kept(fourth.report).at("barycentric"));
    EXPECT_EQ(scores(fourth.report), scores(first.report));
    GraderRun const fifth = grade(dave, exercises, options("erin"));
    EXPECT_TRUE(kept(fifth.report).at("phong")) << "stored again by dave's grading\n" << fifth.output;

    GraderRun const alone = grade(bob, exercises, {"--no-cache", "--sandbox", "auto", "--seed", "bob", "--out", ""});
    for (auto const& [exercise, taken] : kept(alone.report))
        EXPECT_FALSE(taken) << exercise << ": no cache, nothing shared";
    EXPECT_EQ(scores(alone.report), scores(first.report));
    fs::remove_all(root);
}

// Two gradings of one class at once (two batches, or a batch and a `grade --cache`) share the
// cache's folder: alice and bob hand in the same files, whose entries both store and find at the
// same moment, and carol's bresenham.cpp differs by one byte. Started together, on an empty cache
// and then on a full one, each scores as it would alone with no cache.
TEST(SharedBuilds, GradingsAtOnceOnOneCacheEachGetTheirOwnFiles)
{
    fs::path const cache = fresh_folder("cache") / "builds";
    std::vector<std::string> const exercises = {"bresenham", "matrices", "phong"};
    fs::path const alice = copy_of_solutions(), bob = copy_of_solutions(), carol = copy_of_solutions();
    write_file(carol / "bresenham.cpp",
               mutate(read_file(carol / "bresenham.cpp"), {{"if (error > dx)", "if (error < dx)"}}));
    auto options = [&](const std::string& seed, bool cached) {
        std::vector<std::string> o = {"--sandbox", "auto", "--out", "", "--seed", seed};
        if (cached)
            o.insert(o.end(), {"--cache", cache.string()});
        else
            o.push_back("--no-cache");
        return o;
    };
    GraderRun const carol_alone = grade(carol, exercises, options("carol", false));
    ASSERT_LT(carol_alone.report["score"].get<double>(), carol_alone.report["max_score"].get<double>()) << carol_alone.output;
    for (std::string const round : {"an empty cache", "an empty cache again", "a full cache"}) {
        if (round != "a full cache")
            fs::remove_all(cache);
        auto at_once = [&](const fs::path& source, const std::string& seed) {
            return std::async(std::launch::async, [&, source, seed] { return grade(source, exercises, options(seed, true)); });
        };
        auto a = at_once(alice, "alice"), b = at_once(bob, "bob"), c = at_once(carol, "carol");
        GraderRun const for_alice = a.get(), for_bob = b.get(), for_carol = c.get();
        EXPECT_EQ(for_alice.report["score"], for_alice.report["max_score"]) << round << "\n" << for_alice.output;
        EXPECT_EQ(for_bob.report["score"], for_bob.report["max_score"]) << round << "\n" << for_bob.output;
        EXPECT_EQ(scores(for_carol.report), scores(carol_alone.report)) << round << "\n" << for_carol.output;
    }
    std::map<std::string, bool> const found = from_cache(grade(bob, exercises, options("bob", true)).report);
    EXPECT_TRUE(found.at("bresenham") && found.at("matrices")) << "what the three stored is found";
    EXPECT_TRUE(fs::exists(cache / reference_shaders_folder() / "mesa_shader_cache" / "index")) << "phong's references' shaders";
    for (fs::path const& made : {cache.parent_path(), alice, bob, carol})
        fs::remove_all(made);
}

}  // namespace
}  // namespace grader::testing
