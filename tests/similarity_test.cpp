// The similarity report (harness/similarity/): on a generated class, a copy in disguise
// (tests/similarity/) is the top pair of its exercise; the reference and the alternatives, which
// were written apart, are not flagged against one another; the untouched stubs of many students
// are not flagged; the reference handed in is called a leak. Then what a batch writes, and what
// goes wrong: no sim, a file too large, a binary file, a bad threshold.
#include "similarity/class_similarity.hpp"
#include "similarity/similarity.hpp"
#include "support/grader_fixture.hpp"

#include "process/process.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <regex>

namespace grader::testing {
namespace {

using json = nlohmann::json;

fs::path disguised() { return repository() / "tests" / "similarity" / "disguised"; }

void copy_over(const fs::path& from, const fs::path& to)
{
    fs::create_directories(to);
    fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

// stub1..stub5: exercises/ untouched; ref: solutions/; alt: every alternative; copier: the
// alternatives, with scanline.cpp and phong.glsl in disguise.
fs::path generated_class()
{
    fs::path const folder = fresh_folder("similarity-class");
    for (int k = 1; k <= 5; ++k)
        copy_over(repository() / "exercises", folder / ("stub" + std::to_string(k)));
    copy_over(repository() / "exercises", folder / "ref");
    copy_over(repository() / "solutions", folder / "ref");
    copy_over(repository() / "exercises", folder / "alt");
    copy_over(alternatives(), folder / "alt");
    copy_over(folder / "alt", folder / "copier");
    copy_over(disguised(), folder / "copier");
    return folder;
}

const json& file_of(const json& report, const std::string& file)
{
    for (json const& f : report["files"])
        if (f["file"] == file)
            return f;
    throw std::runtime_error("no " + file + " in similarity.json");
}

bool flagged_pair(const json& file, const std::string& a, const std::string& b)
{
    for (json const& p : file["pairs"])
        if (p["a"] == a && p["b"] == b)
            return p["flagged"].get<bool>();
    return false;
}

struct ClassReport {
    GraderRun run;
    fs::path out;
    json report;
};

const ClassReport& class_report()
{
    static ClassReport const made = [] {
        ClassReport r;
        r.out = fresh_folder("similarity-out");
        r.run = run_grader({"similarity", generated_class().string(), "--out", r.out.string()});
        if (fs::exists(r.out / "similarity.json"))
            r.report = json::parse(read_file(r.out / "similarity.json"));
        return r;
    }();
    return made;
}

TEST(Similarity, ACopyInDisguiseIsTheTopPairOfItsExercise)
{
    ClassReport const& r = class_report();
    ASSERT_EQ(r.run.exit_code, 0) << r.run.output;
    for (std::string const file : {"scanline.cpp", "shaders/phong.glsl"}) {
        json const& f = file_of(r.report, file);
        ASSERT_FALSE(f["pairs"].empty()) << file;
        json const& top = f["pairs"][0];
        EXPECT_EQ(top["a"], "alt") << file;
        EXPECT_EQ(top["b"], "copier") << file;
        EXPECT_GE(top["similarity"].get<double>(), 0.85) << file;
        EXPECT_TRUE(top["flagged"].get<bool>()) << file;
        EXPECT_FALSE(top["both_near_reference"].get<bool>()) << file;
    }
    // copier copied alt's other files as they were: those are flagged too, at 100 %
    EXPECT_NE(r.run.output.find("11 pairs at or above 60 %, 10 submitted files close to the reference"), std::string::npos)
        << r.run.output;
}

TEST(Similarity, SolutionsWrittenApartAndUntouchedStubsAreNotFlagged)
{
    json const& report = class_report().report;
    ASSERT_TRUE(report.contains("files")) << class_report().run.output;
    for (json const& f : report["files"]) {
        std::string const file = f["file"];
        EXPECT_EQ(f["handed_in"], 8) << file;
        EXPECT_TRUE(f["problem"].get<std::string>().empty()) << file << ": " << f["problem"];
        for (json const& p : f["pairs"]) {
            EXPECT_NE(p["a"].get<std::string>().substr(0, 4), "stub") << file << ": an untouched stub compared";
            EXPECT_NE(p["b"].get<std::string>().substr(0, 4), "stub") << file << ": an untouched stub compared";
            bool const the_copy = p["a"] == "alt" && p["b"] == "copier";
            if (!the_copy)
                EXPECT_FALSE(p["flagged"].get<bool>()) << file << ": " << p.dump();
        }
        EXPECT_FALSE(flagged_pair(f, "alt", "ref")) << file;
        EXPECT_FALSE(flagged_pair(f, "copier", "ref")) << file;
        // the reference handed in is a leak wherever it has code of its own; nobody else is close to it
        for (json const& n : f["near_reference"])
            EXPECT_EQ(n["student"], "ref") << file;
        if (file != "shaders/normal_map.glsl")  // the reference's normal_from_map: 33 tokens, too few to compare
            EXPECT_EQ(f["near_reference"].size(), 1u) << file;
    }
    EXPECT_EQ(file_of(report, "scanline.cpp")["compared"], 3);  // ref, alt, copier; not the five stubs
}

TEST(Similarity, ThePagesShowTheSharedPassagesSideBySide)
{
    ClassReport const& r = class_report();
    std::string const page = read_file(r.out / "similarity.html");
    EXPECT_NE(page.find("Close to the reference solution"), std::string::npos);
    std::string const link = "similarity/scanline-scanline-cpp/pair-";
    std::size_t const at = page.find(link);
    ASSERT_NE(at, std::string::npos) << "no side-by-side link for scanline's pair";
    std::string const pair_page = read_file(r.out / page.substr(at, page.find('"', at) - at));
    EXPECT_NE(pair_page.find("<h3>alt</h3>"), std::string::npos);
    EXPECT_NE(pair_page.find("<h3>copier</h3>"), std::string::npos);
    EXPECT_GE(count_of(pair_page, "class=\"shared\""), 20u) << "most of both files' lines are shared";
    EXPECT_GE(count_of(pair_page, "class=\"stub\""), 4u) << "the starter code's lines are grey";
    EXPECT_NE(pair_page.find("lines"), std::string::npos);
    std::string const csv = read_file(r.out / "similarity.csv");
    EXPECT_NE(csv.find("scanline,scanline.cpp,alt,copier,"), std::string::npos) << csv;
    EXPECT_NE(csv.find("scanline,scanline.cpp,ref,(the reference solution),1.00,,,yes"), std::string::npos) << csv;
}

TEST(Similarity, TheDisguisedCopiesAreCorrect)
{
    fs::path const source = fresh_folder("disguised");
    copy_over(repository() / "exercises", source);
    copy_over(alternatives(), source);
    copy_over(disguised(), source);
    GraderRun const run = grade(source, {"scanline", "phong"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    for (std::string const exercise : {"scanline", "phong"})
        EXPECT_EQ(exercise_of(run.report, exercise)["score"], exercise_of(run.report, exercise)["max_score"]) << run.output;
}

// compare_file, on texts made here
SimilarityInput scanline_input(std::vector<HandedInText> handed_in)
{
    SimilarityInput input;
    input.exercise = "scanline";
    input.file = "scanline.cpp";
    input.stub = read_file(repository() / "exercises" / "scanline.cpp");
    input.reference = read_file(repository() / "solutions" / "scanline.cpp");
    input.handed_in = std::move(handed_in);
    return input;
}

TEST(Similarity, ACopyPaddedWithMoreCodeIsStillFlagged)
{
    std::string const alternative = read_file(alternatives() / "scanline.cpp");
    std::string padded = alternative;
    for (int k = 0; k < 12; ++k)  // three times the code, none of it the other's
        padded += "\nnamespace pad" + std::to_string(k) + " { int f(int a, int b) { int c = a * " + std::to_string(k) +
                  "; for (int i = 0; i < b; ++i) { c += i % 7 == 0 ? a : b; if (c > 1000) c -= 999; } return c + a - b; } "
                  "double g(double x) { return x * x - 3.0 * x + 2.0 / (1.0 + x * x); } }\n";
    FileSimilarity const r = compare_file(scanline_input({{"a", alternative}, {"b", padded}}), {});
    ASSERT_TRUE(r.problem.empty()) << r.problem;
    ASSERT_EQ(r.pairs.size(), 1u);
    EXPECT_GE(r.pairs[0].similarity, 0.9);
    EXPECT_GE(r.pairs[0].a_in_b, 0.9);
    EXPECT_LT(r.pairs[0].b_in_a, 0.5);
}

TEST(Similarity, TheSameFileHandedInThriceIsThreePairsAndAStubWithALineIsNotCompared)
{
    std::string const alternative = read_file(alternatives() / "scanline.cpp");
    std::string const stub = read_file(repository() / "exercises" / "scanline.cpp");
    std::string const one_line = mutate(stub, {{"    return {};", "    return {Span{p0.y, p0.x, p1.x}};"}});
    FileSimilarity const r = compare_file(
        scanline_input({{"a", alternative}, {"b", alternative}, {"c", alternative}, {"d", one_line}, {"e", one_line}}), {});
    ASSERT_TRUE(r.problem.empty()) << r.problem;
    EXPECT_EQ(r.distinct, 2u);
    EXPECT_EQ(r.compared, 3u);
    ASSERT_GE(r.pairs.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k)
        EXPECT_EQ(r.pairs[k].similarity, 1) << r.pairs[k].a << " " << r.pairs[k].b;
    for (SimilarPair const& p : r.pairs)
        EXPECT_TRUE(p.a != "d" && p.b != "d" && p.a != "e" && p.b != "e") << p.a << " " << p.b;
}

TEST(Similarity, AHugeOrBinaryFileCostsOnlyItsOwnComparison)
{
    std::string const alternative = read_file(alternatives() / "scanline.cpp");
    std::string binary(4096, '\0');
    std::mt19937 random(7);
    for (char& c : binary)
        c = char(random());
    std::string huge;
    while (huge.size() <= most_compared_bytes)
        huge += read_file(repository() / "solutions" / "bresenham.cpp");
    FileSimilarity const r = compare_file(
        scanline_input({{"a", alternative}, {"b", alternative + "\n// mine\n"}, {"bin", binary}, {"huge", huge}}), {});
    ASSERT_TRUE(r.problem.empty()) << r.problem;
    EXPECT_EQ(r.too_large, std::vector<std::string>{"huge"});
    ASSERT_FALSE(r.pairs.empty());
    EXPECT_EQ(r.pairs[0].a, "a");
    EXPECT_EQ(r.pairs[0].b, "b");
    EXPECT_EQ(r.pairs[0].similarity, 1);
}

TEST(Similarity, RepetitiveFilesCannotTakeTheOthersComparisonAway)
{
    // forty students hand in 60 KB of the reference again and again (half of them with its names
    // renamed in each copy), and three a 12 KB file of one word, beside a hundred files like the
    // others': sim on all of them ran for 43 s, and three files of one word for four minutes (red
    // team 21). They are listed, not compared, and the copy is found.
    std::string const alternative = read_file(alternatives() / "scanline.cpp");
    std::string const reference = read_file(repository() / "solutions" / "scanline.cpp");
    std::vector<HandedInText> handed_in;
    for (int k = 0; k < 100; ++k)
        handed_in.push_back({"n" + std::to_string(100 + k), (k % 2 ? alternative : reference) + "\n// " + std::to_string(k) + "\n"});
    handed_in.push_back({"a", alternative + "\n/* a */\n"});
    handed_in.push_back({"b", alternative + "\n/* b */\n"});
    for (int k = 0; k < 40; ++k) {
        std::string repeated = "// " + std::to_string(k) + "\n";
        for (int copy = 0; repeated.size() + reference.size() < 60000; ++copy)
            repeated += k % 2 ? std::regex_replace(reference, std::regex("\\b(y_low|span|table|pixel)\\b"),
                                                   "$1_" + std::to_string(copy))
                              : reference;
        handed_in.push_back({"big" + std::to_string(k), repeated});
    }
    std::string one_word;
    for (int line = 0; line < 150; ++line) {
        for (int w = 0; w < 40; ++w)
            one_word += "a ";
        one_word += "\n";
    }
    for (std::string const who : {"word1", "word2", "word3"})
        handed_in.push_back({who, one_word + "// " + who + "\n"});
    SimOptions options;
    options.wall_seconds = 20;
    auto const start = Clock::now();
    FileSimilarity const r = compare_file(scanline_input(handed_in), options);
    ASSERT_TRUE(r.problem.empty()) << r.problem;
    EXPECT_LT(seconds_since(start), 20);
    EXPECT_EQ(r.too_repetitive.size(), 43u);
    EXPECT_TRUE(r.too_large.empty());
    EXPECT_EQ(r.compared, 102u);
    bool found = false;
    for (SimilarPair const& p : r.pairs)
        found = found || (p.a == "a" && p.b == "b" && p.similarity == 1);
    EXPECT_TRUE(found);
}

TEST(Similarity, CheapDisguisesAreSeenThrough)
{
    // red team 21's copies of the alternative, each correct: sim alone gave them 0 %, 0 % and 54 %
    std::string const alternative = read_file(alternatives() / "scanline.cpp");
    fs::path const evasions = repository() / "tests" / "similarity" / "evasions";
    for (std::string const copy : {"empty_macro.cpp", "line_splices.cpp", "one_macro.cpp"}) {
        FileSimilarity const r = compare_file(scanline_input({{"original", alternative}, {"copy", read_file(evasions / copy)}}), {});
        ASSERT_TRUE(r.problem.empty()) << r.problem;
        ASSERT_EQ(r.pairs.size(), 1u) << copy;
        EXPECT_GE(r.pairs[0].similarity, 0.85) << copy;
    }
}

TEST(Similarity, RepeatingAPassageFramesNobody)
{
    // a file that repeats two idioms eight times, named so that sim scans it first or last, against
    // an independent alternative: never flagged; the stub with the same idioms is no leak
    std::string const alternative = read_file(alternatives() / "scanline.cpp");
    fs::path const framing = repository() / "tests" / "similarity" / "framing";
    std::string const framer = read_file(framing / "framer.cpp");
    for (auto const& [framer_name, victim] : {std::pair{"aaa", "zoe"}, std::pair{"zzz", "abe"}}) {
        FileSimilarity const r = compare_file(scanline_input({{framer_name, framer}, {victim, alternative}}), {});
        ASSERT_TRUE(r.problem.empty()) << r.problem;
        for (SimilarPair const& p : r.pairs)
            EXPECT_LT(p.similarity, 0.4) << framer_name << " " << victim << ": " << p.a_in_b << " " << p.b_in_a;
    }
    FileSimilarity const r = compare_file(
        scanline_input({{"innocent", read_file(framing / "stub_with_idioms.cpp")}, {"other", alternative}}), {});
    for (NearReference const& n : r.near_reference)
        EXPECT_NE(n.student, "innocent") << n.similarity;
    for (SimilarPair const& p : r.pairs)
        EXPECT_LT(p.similarity, 0.6) << p.a << " " << p.b;
}

TEST(Similarity, AFolderNamedLikeThePagesIsNeverRemoved)
{
    // a class folder called similarity, and the report's --out its parent (red team 21: deleted)
    fs::path const root = fresh_folder("similarity-named");
    copy_over(repository() / "exercises", root / "similarity" / "alice");
    copy_over(repository() / "exercises", root / "similarity" / "bob");
    fs::copy(alternatives() / "scanline.cpp", root / "similarity" / "alice" / "scanline.cpp", fs::copy_options::overwrite_existing);
    GraderRun const run = run_grader({"similarity", (root / "similarity").string(), "--out", root.string()});
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find("is not the similarity report's pages folder"), std::string::npos) << run.output;
    EXPECT_TRUE(fs::exists(root / "similarity" / "alice" / "scanline.cpp"));
    EXPECT_TRUE(fs::exists(root / "similarity" / "bob" / "scanline.cpp"));
    // the report's own pages are replaced by the next run's
    fs::path const out = fresh_folder("similarity-rerun");
    ASSERT_EQ(run_grader({"similarity", (root / "similarity").string(), "--out", out.string()}).exit_code, 0);
    write_file(out / "similarity" / "old-page.html", "an earlier run's");
    ASSERT_EQ(run_grader({"similarity", (root / "similarity").string(), "--out", out.string()}).exit_code, 0);
    EXPECT_FALSE(fs::exists(out / "similarity" / "old-page.html"));
}

TEST(Similarity, TheThresholdComesFromGraderJson)
{
    fs::path const rubric = fresh_folder("similarity-rubric") / "grader.json";
    json j = json::parse(read_file(repository() / "grader.json"));
    j["similarity"] = {{"report_above", 0.99}};
    write_file(rubric, j.dump(2));
    fs::path const out = fresh_folder("similarity-strict");
    GraderRun const run = run_grader({"similarity", generated_class().string(), "--out", out.string(), "--rubric",
                                      rubric.string(), "--exercise", "scanline"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("0 pairs at or above 99 %"), std::string::npos) << run.output;
    EXPECT_EQ(json::parse(read_file(out / "similarity.json"))["threshold"], 0.99);

    j["similarity"] = {{"report_above", 1.5}};
    write_file(rubric, j.dump(2));
    GraderRun const bad = run_grader({"similarity", generated_class().string(), "--rubric", rubric.string()});
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.output.find("grader.json: similarity.report_above"), std::string::npos) << bad.output;
}

TEST(Similarity, WithoutTheToolItSaysWhatToInstall)
{
    SpawnOptions options;
    options.argv = {grader_path().string(), "similarity", generated_class().string()};
    options.environment = {"PATH=" + fresh_folder("no-sim").string(), "LANG=C.UTF-8", "HOME=/tmp"};
    CommandResult const r = run_command(options, 60, 1 << 20);
    EXPECT_EQ(r.status.code, 2) << r.output;
    EXPECT_NE(r.output.find("sim_c++ is not installed (Debian's similarity-tester: apt-get install similarity-tester)"),
              std::string::npos) << r.output;
}

TEST(Similarity, TheBatchWritesItAndTheClassReportLinksIt)
{
    fs::path const class_folder = fresh_folder("similarity-batch");
    copy_over(repository() / "exercises", class_folder / "stub");
    copy_over(repository() / "exercises", class_folder / "alt");
    fs::copy(alternatives() / "scanline.cpp", class_folder / "alt" / "scanline.cpp", fs::copy_options::overwrite_existing);
    copy_over(repository() / "exercises", class_folder / "copier");
    fs::copy(disguised() / "scanline.cpp", class_folder / "copier" / "scanline.cpp", fs::copy_options::overwrite_existing);
    fs::path const out = fresh_folder("similarity-batch-out");
    GraderRun const run = run_grader({"batch", class_folder.string(), "--out", out.string(), "--jobs", "2", "--exercise", "scanline"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("Similar submissions"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("1 pair at or above 60 %"), std::string::npos) << run.output;
    std::string const index = read_file(out / "index.html");
    EXPECT_NE(index.find("<a href=\"similarity.html\">Similar submissions</a>: 1 pair at or above 60 %"), std::string::npos);
    json const report = json::parse(read_file(out / "similarity.json"));
    ASSERT_EQ(report["files"].size(), 1u) << "--exercise scanline compares scanline's file only";
    EXPECT_EQ(report["files"][0]["pairs"][0]["a"], "alt");
    EXPECT_EQ(report["files"][0]["pairs"][0]["b"], "copier");

    // `grader similarity` on the graded folder writes it again there, from the files the batch took
    fs::remove(out / "similarity.html");
    GraderRun const again = run_grader({"similarity", out.string()});
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_TRUE(fs::exists(out / "similarity.html"));
    EXPECT_NE(read_file(out / "similarity.html").find("&larr; the class"), std::string::npos);

    GraderRun const without = run_grader({"batch", class_folder.string(), "--out", out.string(), "--exercise", "scanline",
                                          "--no-similarity"});
    EXPECT_EQ(without.output.find("Similar submissions"), std::string::npos) << without.output;
}

}  // namespace
}  // namespace grader::testing
