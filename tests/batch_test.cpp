// `grader batch`: a class folder of subfolders and archives, graded, resumed, regraded after a
// rubric change and after a student's change, with what was taken from each submission, the
// tables, and the class report opened in headless Chromium.
#include "batch/unpack_archive.hpp"
#include "batch/write_archive.hpp"
#include "support/grader_fixture.hpp"

#include "process/process.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace grader::testing {
namespace {

std::vector<std::string> const some_exercises = {"--exercise", "barycentric", "--exercise", "scanline",
                                                 "--exercise", "phong"};

GraderRun batch(const fs::path& class_folder, const fs::path& out, std::vector<std::string> more = {})
{
    std::vector<std::string> arguments = {"batch", class_folder.string(), "--out", out.string(), "--jobs", "2"};
    arguments.insert(arguments.end(), some_exercises.begin(), some_exercises.end());
    arguments.insert(arguments.end(), more.begin(), more.end());
    return run_grader(arguments);
}

// summary.csv: student -> column -> value
std::map<std::string, std::map<std::string, std::string>> read_summary(const fs::path& csv)
{
    std::istringstream in(read_file(csv));
    std::string line;
    std::getline(in, line);
    std::vector<std::string> columns;
    for (std::istringstream header(line); std::getline(header, line, ',');)
        columns.push_back(line);
    std::map<std::string, std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::string field;
        bool quoted = false;
        for (char c : line) {
            if (c == '"')
                quoted = !quoted;
            else if (c == ',' && !quoted)
                fields.push_back(field), field.clear();
            else
                field += c;
        }
        fields.push_back(field);
        for (std::size_t k = 0; k < columns.size() && k < fields.size(); ++k)
            rows[fields[0]][columns[k]] = fields[k];
    }
    return rows;
}

nlohmann::json read_json(const fs::path& path) { return nlohmann::json::parse(read_file(path)); }

// A class: folders, a nested .tar.gz, a flat .zip, an archive that climbs out, one that reads
// another student's files, and a file that is no submission.
fs::path make_class()
{
    fs::path const root = fresh_folder("class");
    fs::path const class_folder = root / "class";
    fs::create_directories(class_folder);
    fs::copy(repository() / "solutions", class_folder / "alice", fs::copy_options::recursive);
    fs::copy(repository() / "exercises", class_folder / "bob", fs::copy_options::recursive);

    fs::path const carol = copy_of_solutions();  // phong left as the stub, and notes of her own
    fs::copy_file(repository() / "exercises/shaders/phong.glsl", carol / "shaders/phong.glsl",
                  fs::copy_options::overwrite_existing);
    write_file(carol / "notes.md", "my notes\n");
    write_archive(class_folder / "carol.tar.gz", carol, ArchiveFormat::tar_gz, "carol-tp/");
    fs::remove_all(carol);

    fs::path const dave = copy_of_solutions();  // his shaders beside the .cpp files; scanline broken
    for (auto const& shader : fs::directory_iterator(dave / "shaders"))
        fs::rename(shader.path(), dave / shader.path().filename());
    fs::remove(dave / "shaders");
    fs::copy_file(repository() / "tests/submissions/hostile/compile_error/scanline.cpp", dave / "scanline.cpp",
                  fs::copy_options::overwrite_existing);
    write_archive(class_folder / "dave.zip", dave, ArchiveFormat::zip);
    fs::remove_all(dave);

    write_archive(class_folder / "erin.zip", {{"barycentric.cpp", "int x;\n"}, {"../../escaped.cpp", "int y;\n"}},
                  ArchiveFormat::zip);

    fs::copy(repository() / "solutions", class_folder / "mallory", fs::copy_options::recursive);
    std::ofstream(class_folder / "mallory/barycentric.cpp", std::ios::app)
        << "\n#include <cstdio>\n#include <cstdlib>\nnamespace {\nstruct Peek { Peek() {\n"
        << "    if (std::fopen(\"" << (class_folder / "alice/barycentric.cpp").string() << "\", \"r\")) std::abort();\n"
        << "} } const peek;\n}\n";

    write_file(class_folder / "readme.txt", "not a submission\n");
    return class_folder;
}

// Red team 11: an entry passed over for its long name was still decompressed, outside the count of
// what an archive unpacks to: a 1.3 MB archive of 1 TiB of zeros held a whole batch. Every
// entry's bytes count, those passed over too.
TEST(Batch, AnArchiveCountsTheBytesOfTheEntriesItPassesOver)
{
    fs::path const folder = fresh_folder("bomb");
    std::string const long_name = std::string(1100, 'a') + ".cpp";
    write_archive(folder / "bomb.tar.gz", {{long_name, std::string(std::size_t(80) << 20, '\0')}}, ArchiveFormat::tar_gz);
    EXPECT_LT(fs::file_size(folder / "bomb.tar.gz"), std::uintmax_t(1) << 20);
    auto const start = std::chrono::steady_clock::now();
    try {
        unpack_archive(folder / "bomb.tar.gz", folder / "into");
        ADD_FAILURE() << "80 MiB passed over, more than an archive may unpack to";
    } catch (std::runtime_error const& e) {
        EXPECT_NE(std::string(e.what()).find("MiB"), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
    fs::remove_all(folder);
}

// Red team 11: a name with escape sequences (a folder, an archive's entry, a file that is not a
// submission) reached the batch's progress lines and summary raw, and a name that begins with
// "-" or "=" was a formula in summary.csv.
TEST(Batch, NamesReachTheTerminalPrintableAndTheSpreadsheetAsText)
{
    fs::path const class_folder = fresh_folder("odd-names");
    fs::copy(repository() / "exercises", class_folder / "\x1b[2J\x1b[Heve", fs::copy_options::recursive);
    fs::copy(repository() / "exercises", class_folder / "-C2-C3", fs::copy_options::recursive);
    write_file(class_folder / "\x1b]0;title\x07notes.txt", "not a submission\n");
    GraderRun const run = batch(class_folder, class_folder.parent_path() / (class_folder.filename().string() + "-out"),
                                {"--exercise", "barycentric"});
    std::string const csv = read_file(class_folder.parent_path() / (class_folder.filename().string() + "-out") / "summary.csv");
    fs::remove_all(class_folder.parent_path() / (class_folder.filename().string() + "-out"));
    fs::remove_all(class_folder);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_EQ(run.output.find('\x1b'), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find('\x07'), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("not a submission (neither a folder nor an archive): ?]0;title?notes.txt"), std::string::npos)
        << run.output;
    EXPECT_NE(csv.find("\n'-C2-C3,"), std::string::npos) << csv;
}

TEST(Batch, GradesAClassResumesAndSaysWhatMoved)
{
    GRADER_NEEDS_SANDBOX();  // mallory's attack
    fs::path const class_folder = make_class();
    fs::path const out = class_folder.parent_path() / "graded";

    // the first run: everyone graded, each from where their files were
    GraderRun const first = batch(class_folder, out);
    ASSERT_EQ(first.exit_code, 1) << "erin's archive cannot be read: nothing of hers was graded\n" << first.output;
    EXPECT_NE(first.output.find("not a submission (neither a folder nor an archive): readme.txt"), std::string::npos)
        << first.output;
    auto summary = read_summary(out / "summary.csv");
    ASSERT_EQ(summary.size(), 6u) << read_file(out / "summary.csv");
    EXPECT_EQ(summary["alice"]["score"], "91");
    EXPECT_EQ(summary["alice"]["max_score"], "91");
    EXPECT_EQ(summary["bob"]["score"], "0");
    EXPECT_EQ(summary["carol"]["phong"], "0");
    EXPECT_EQ(summary["carol"]["scanline"], "32");
    EXPECT_EQ(summary["dave"]["scanline"], "0");
    EXPECT_EQ(summary["dave"]["phong"], "34") << "a shader beside the .cpp files is taken";
    EXPECT_EQ(summary["erin"]["score"], "0");
    EXPECT_EQ(summary["mallory"]["barycentric"], "25") << "the sandbox hides the other submissions";
    EXPECT_EQ(summary["alice"]["phong.phong_ambient"], "2");
    EXPECT_EQ(read_json(out / "students/alice/report.json")["seed"], "alice") << "cases drawn for each student";
    EXPECT_EQ(read_json(out / "students/carol/report.json")["seed"], "carol");

    nlohmann::json const carol = read_json(out / "students/carol/taken.json");
    EXPECT_EQ(carol["root"], "carol-tp");
    EXPECT_NE(carol["ignored"].dump().find("carol-tp/notes.md"), std::string::npos) << carol;
    nlohmann::json const dave = read_json(out / "students/dave/taken.json");
    EXPECT_NE(dave["taken"].dump().find(R"({"file":"shaders/phong.glsl","from":"phong.glsl"})"), std::string::npos) << dave;
    nlohmann::json const erin = read_json(out / "students/erin/taken.json");
    EXPECT_NE(erin["problem"].get<std::string>().find("the entry ../../escaped.cpp points outside the archive"),
              std::string::npos) << erin;
    EXPECT_FALSE(fs::exists(out / "escaped.cpp") || fs::exists(class_folder.parent_path() / "escaped.cpp"));
    for (std::string const student : {"alice", "bob", "carol", "dave", "erin", "mallory"}) {
        EXPECT_TRUE(fs::exists(out / "students" / student / "report.json")) << student;
        EXPECT_TRUE(fs::exists(out / "students" / student / "index.html")) << student;
    }
    nlohmann::json const json_summary = read_json(out / "summary.json");
    EXPECT_EQ(json_summary["students"].size(), 6u);

    // what went wrong, by student: in summary.csv and .json, the class table and the last lines
    EXPECT_EQ(summary["alice"]["problems"], "");
    EXPECT_EQ(summary["bob"]["problems"], "") << "the stubs compile: wrong answers are no problem of this kind";
    EXPECT_EQ(summary["dave"]["problems"], "does not compile: scanline");
    EXPECT_EQ(summary["carol"]["problems"], "files skipped: carol-tp/notes.md");
    EXPECT_EQ(summary["erin"]["problems"].rfind("unreadable archive: ", 0), 0u) << summary["erin"]["problems"];
    for (auto const& student : json_summary["students"])
        if (student["student"] == "dave") {
            ASSERT_EQ(student["problems"].size(), 1u) << student["problems"];
            EXPECT_EQ(student["problems"][0]["kind"], "does not compile");
            EXPECT_EQ(student["problems"][0]["exercises"], nlohmann::json::array({"scanline"}));
        }
    EXPECT_NE(first.output.find("Problems: 1 unreadable archive (erin); 1 does not compile (dave); 1 files skipped (carol)"),
              std::string::npos) << first.output;
    EXPECT_NE(first.output.find("not graded: erin: "), std::string::npos) << first.output;
    std::string const table = read_file(out / "index.html");
    EXPECT_NE(table.find(R"(data-kinds="does not compile" data-places="does not compile@scanline")"), std::string::npos);
    EXPECT_NE(table.find(R"(<select id="problem-filter">)"), std::string::npos);
    EXPECT_NE(table.find("<td class=\"name problems\">does not compile: scanline</td>"), std::string::npos);
    std::string const dave_page = read_file(out / "students/dave/index.html");
    EXPECT_EQ(count_of(dave_page, "does not compile"), 1u) << "a compile error is shown once, above its tests:\n" << dave_page;
    EXPECT_NE(dave_page.find("<pre class=\"build-log\">"), std::string::npos);
    EXPECT_NE(dave_page.find("^"), std::string::npos) << "the compiler's caret under the line";
    std::string const index = read_file(out / "index.html");
    EXPECT_NE(index.find("students/carol/index.html"), std::string::npos);
    EXPECT_NE(index.find("<title>100 %: 2</title>"), std::string::npos) << "alice and mallory: full marks, a bar of their own";
    EXPECT_NE(index.find("<title>90-99 %: 0</title>"), std::string::npos);
    EXPECT_NE(index.find("<title>0-9 %: 1</title>"), std::string::npos) << "bob (erin, not graded, is not counted)";
    EXPECT_NE(index.find("5 submissions graded"), std::string::npos);
    EXPECT_NE(index.find("1 not graded"), std::string::npos);

    // again, nothing changed: nothing graded
    GraderRun const second = batch(class_folder, out);
    ASSERT_EQ(second.exit_code, 1) << second.output;  // erin's archive, still
    EXPECT_NE(second.output.find("6 submissions: 0 graded, 5 unchanged since the last run, 1 not graded"), std::string::npos)
        << second.output;
    EXPECT_LT(second.seconds, first.seconds / 3);
    EXPECT_EQ(read_summary(out / "summary.csv")["alice"]["score"], "91");

    // the rubric's points changed: every student re-scored from the stored results, nothing run,
    // and the points that moved listed with why
    // (in grader.json's order: the tests run in it, and another order is graded again)
    nlohmann::ordered_json rubric = nlohmann::ordered_json::parse(read_file(repository() / "grader.json"));
    rubric["exercises"]["phong"]["tests"]["phong_ambient"]["points"] = 5;
    fs::path const new_rubric = class_folder.parent_path() / "grader.json";
    write_file(new_rubric, rubric.dump(2));
    std::string const log_before = read_file(out / "students/alice/grader.log");
    GraderRun const third = batch(class_folder, out, {"--rubric", new_rubric.string()});
    ASSERT_EQ(third.exit_code, 1) << third.output;  // erin's archive, still
    EXPECT_NE(third.output.find("6 submissions: 0 graded, 5 re-scored from their stored results (only points changed), "
                                "0 unchanged since the last run, 1 not graded"),
              std::string::npos) << third.output;
    std::string const log_after = read_file(out / "students/alice/grader.log");
    EXPECT_EQ(log_after.rfind(log_before, 0), 0u) << "alice's grader did not run again:\n" << log_after;
    EXPECT_NE(log_after.find("re-scored from this report by " + new_rubric.string() + ", nothing run: 94/94"),
              std::string::npos) << log_after;
    EXPECT_NE(third.output.find("nothing to run: only points changed, and 5 submissions were re-scored"), std::string::npos)
        << third.output;
    EXPECT_LT(third.seconds, first.seconds / 3);
    EXPECT_EQ(read_summary(out / "summary.csv")["alice"]["state"], "points changed");
    EXPECT_EQ(read_json(out / "students/alice/report.json")["max_score"], 94);
    std::string const changes = read_file(out / "changes.txt");
    EXPECT_NE(changes.find("alice: phong.phong_ambient: 2 -> 5 (the rubric gives it 5 points, was 2)"), std::string::npos)
        << changes;
    EXPECT_EQ(changes.find("bob:"), std::string::npos) << "bob's zero did not move:\n" << changes;
    EXPECT_EQ(read_summary(out / "summary.csv")["alice"]["score"], "94");

    // one student changed a file: only they are graded again
    fs::copy_file(repository() / "solutions/barycentric.cpp", class_folder / "bob/barycentric.cpp",
                  fs::copy_options::overwrite_existing);
    GraderRun const fourth = batch(class_folder, out, {"--rubric", new_rubric.string()});
    ASSERT_EQ(fourth.exit_code, 1) << fourth.output;  // erin's archive, still
    EXPECT_NE(fourth.output.find("1 graded, 4 unchanged"), std::string::npos) << fourth.output;
    EXPECT_NE(fourth.output.find("bob: 25/94 (submission changed"), std::string::npos) << fourth.output;
    nlohmann::json const bob = read_json(out / "students/bob/report.json");
    EXPECT_EQ(exercise_of(bob, "barycentric")["kept"], false) << "its file changed";
    EXPECT_EQ(exercise_of(bob, "scanline")["kept"], false) << "it builds on barycentric";
    EXPECT_EQ(exercise_of(bob, "phong")["kept"], false) << "its part of the rubric changed since it was graded";

    EXPECT_NE(read_file(out / "changes.txt").find("bob: barycentric.ray_hits: 0 -> 3 (now passed, was failed)"),
              std::string::npos) << read_file(out / "changes.txt");

    // and again: of bob's exercises, those whose files and part of the rubric did not change since
    // they were graded are kept, nothing run
    fs::copy_file(repository() / "solutions/scanline.cpp", class_folder / "bob/scanline.cpp",
                  fs::copy_options::overwrite_existing);
    GraderRun const fifth = batch(class_folder, out, {"--rubric", new_rubric.string()});
    ASSERT_EQ(fifth.exit_code, 1) << fifth.output;
    EXPECT_NE(fifth.output.find("2 exercises kept)"), std::string::npos) << fifth.output;
    nlohmann::json const bob_again = read_json(out / "students/bob/report.json");
    EXPECT_EQ(exercise_of(bob_again, "barycentric")["kept"], true);
    EXPECT_EQ(exercise_of(bob_again, "phong")["kept"], true);
    EXPECT_EQ(exercise_of(bob_again, "scanline")["kept"], false);
    EXPECT_EQ(exercise_of(bob_again, "scanline")["score"], 30) << "its speed test runs bob's own bresenham.cpp, the stub";
    EXPECT_EQ(exercise_of(bob_again, "barycentric")["score"], exercise_of(bob, "barycentric")["score"]);
    EXPECT_TRUE(fs::is_regular_file(out / "students/bob/images/phong/render_flat.student.png")) << "its images kept";
    EXPECT_FALSE(fs::exists(out / "students/bob/earlier-report.json"));
    // --regrade grades everything again: nothing kept
    fs::copy_file(repository() / "exercises/scanline.cpp", class_folder / "bob/scanline.cpp",
                  fs::copy_options::overwrite_existing);
    GraderRun const regraded = batch(class_folder, out, {"--rubric", new_rubric.string(), "--regrade"});
    ASSERT_EQ(regraded.exit_code, 1) << regraded.output;
    for (auto const& e : read_json(out / "students/bob/report.json")["exercises"])
        EXPECT_EQ(e["kept"], false) << e["name"];
    fs::remove_all(class_folder.parent_path());
}

// --regrade grades again even when only points changed (where the stored results are not trusted).
TEST(Batch, RegradeRunsAgainWhenOnlyPointsChanged)
{
    fs::path const root = fresh_folder("regrade-points");
    fs::create_directories(root / "class/alice");
    fs::copy_file(repository() / "solutions/bresenham.cpp", root / "class/alice/bresenham.cpp");
    std::vector<std::string> const args = {"batch", (root / "class").string(), "--out", (root / "out").string(),
                                           "--exercise", "bresenham"};
    ASSERT_EQ(run_grader(args).exit_code, 0);
    nlohmann::ordered_json rubric = nlohmann::ordered_json::parse(read_file(repository() / "grader.json"));
    rubric["exercises"]["bresenham"]["tests"]["single_pixel"]["points"] = 3;
    write_file(root / "grader.json", rubric.dump(2));
    std::vector<std::string> again = args;
    again.insert(again.end(), {"--rubric", (root / "grader.json").string(), "--regrade"});
    GraderRun const regraded = run_grader(again);
    ASSERT_EQ(regraded.exit_code, 0) << regraded.output;
    EXPECT_NE(regraded.output.find("1 submission: 1 graded, 0 unchanged"), std::string::npos) << regraded.output;
    EXPECT_EQ(read_summary(root / "out/summary.csv")["alice"]["state"], "rubric changed");
    EXPECT_EQ(read_summary(root / "out/summary.csv")["alice"]["score"], "23");
    fs::remove_all(root);
}

// Red team 29: a class graded with --sandbox off, then again in the sandbox, kept its unconfined
// results ("unchanged"): the sandbox's level is part of what decides them now.
TEST(Batch, ResultsGradedUnconfinedDoNotStandForConfinedOnes)
{
    fs::path const root = fresh_folder("batch-sandbox");
    fs::create_directories(root / "class/alice");
    fs::copy_file(repository() / "solutions/bresenham.cpp", root / "class/alice/bresenham.cpp");
    std::vector<std::string> const args = {"batch", (root / "class").string(), "--out", (root / "out").string(),
                                           "--exercise", "bresenham"};
    std::vector<std::string> unconfined = args;
    unconfined.insert(unconfined.end(), {"--sandbox", "off"});
    GraderRun const first = run_grader(unconfined);
    ASSERT_EQ(first.exit_code, 0) << first.output;
    EXPECT_FALSE(fs::exists(root / "out/.build-cache")) << "unconfined, no cache shared by the class";
    GraderRun const off_again = run_grader(unconfined);
    EXPECT_NE(off_again.output.find("1 submission: 0 graded, 1 unchanged"), std::string::npos) << off_again.output;
    GraderRun const confined = run_grader(args);
    ASSERT_EQ(confined.exit_code, 0) << confined.output;
    EXPECT_NE(confined.output.find("1 submission: 1 graded, 0 unchanged"), std::string::npos) << confined.output;
    EXPECT_EQ(read_summary(root / "out/summary.csv")["alice"]["state"], "sandbox changed");
    GraderRun const cached = run_grader({"batch", (root / "class").string(), "--out", (root / "out").string(),
                                         "--exercise", "bresenham", "--sandbox", "off", "--cache",
                                         (root / "cache").string()});
    EXPECT_EQ(cached.exit_code, 2) << cached.output;
    EXPECT_NE(cached.output.find("a shared cache needs a sandbox"), std::string::npos) << cached.output;
    fs::remove_all(root);
}

// In the sandbox, the references' runs under the students' seeds of the exercises that render are
// forked from a server of each reference's program (batch/reference_servers.hpp), and the batch
// says so; unconfined, none is started (the students' code runs as the grader). The scores are
// the same either way.
TEST(Batch, TheReferencesRunsAreForkedFromServersInTheSandboxOnly)
{
    fs::path const root = fresh_folder("batch-servers");
    fs::create_directories(root / "class/alice");
    fs::copy_file(repository() / "solutions/matrices.cpp", root / "class/alice/matrices.cpp");
    fs::copy_file(repository() / "solutions/normals.cpp", root / "class/alice/normals.cpp");
    fs::copy_file(repository() / "solutions/shaders/phong.glsl", root / "class/alice/phong.glsl");
    fs::copy_file(repository() / "solutions/bresenham.cpp", root / "class/alice/bresenham.cpp");
    std::vector<std::string> const args = {"batch", (root / "class").string(), "--exercise", "matrices",
                                           "--exercise", "normals", "--exercise", "phong"};
    auto with = [&](const std::string& out, const std::string& sandbox) {
        std::vector<std::string> all = args;
        all.insert(all.end(), {"--out", (root / out).string(), "--sandbox", sandbox});
        return all;
    };
    GraderRun const confined = run_grader(with("confined", "auto"));  // bubblewrap, or users where it cannot be
    ASSERT_EQ(confined.exit_code, 0) << confined.output;
    EXPECT_NE(confined.output.find("The references' runs under the seeds: forked from 2 servers of their programs\n"),
              std::string::npos)
        << "normals' and phong's (matrices' reference opens no GL context)\n" << confined.output;
    GraderRun const unconfined = run_grader(with("unconfined", "off"));
    ASSERT_EQ(unconfined.exit_code, 0) << unconfined.output;
    EXPECT_EQ(unconfined.output.find("The references' runs"), std::string::npos) << unconfined.output;
    auto served = read_summary(root / "confined/summary.csv")["alice"];
    auto spawned = read_summary(root / "unconfined/summary.csv")["alice"];
    EXPECT_EQ(served["score"], spawned["score"]);
    EXPECT_EQ(served["score"], served["max_score"]) << confined.output;
    fs::remove_all(root);
}

// The batch reads the harness's files once and gives its graders their key (--harness-key), and
// the sandbox it chose (--sandbox-tried: not tried again by each): an exercise's input key is then
// the one a grading of the same files on its own computes, so that what the batch kept and what a
// grader alone keeps stand for each other (--reuse, the build cache).
TEST(Batch, ItsGradersKeyTheirInputsAsAGradingAloneDoes)
{
    fs::path const root = fresh_folder("batch-harness-key");
    fs::create_directories(root / "class/alice");
    fs::copy_file(repository() / "solutions/matrices.cpp", root / "class/alice/matrices.cpp");
    GraderRun const batch = run_grader({"batch", (root / "class").string(), "--exercise", "matrices", "--out",
                                        (root / "out").string(), "--sandbox", "auto", "--no-similarity"});
    ASSERT_EQ(batch.exit_code, 0) << batch.output;
    std::string const log = read_file(root / "out/students/alice/grader.log");
    GraderRun const alone = run_grader({"grade", "--source", (root / "class/alice").string(), "--exercise", "matrices",
                                        "--seed", "alice", "--sandbox", "auto"});
    ASSERT_EQ(alone.exit_code, 0) << alone.output;
    nlohmann::json const in_batch = read_json(root / "out/students/alice/report.json")["exercises"][0];
    nlohmann::json const on_its_own = alone.report["exercises"][0];
    EXPECT_EQ(in_batch["input_key"], on_its_own["input_key"]) << log;
    EXPECT_EQ(in_batch["score"], in_batch["max_score"]) << log;
    fs::remove_all(root);
}

TEST(Batch, UsageErrorsSayWhatIsWrong)
{
    fs::path const root = fresh_folder("usage");
    GraderRun const missing = run_grader({"batch", (root / "nowhere").string(), "--out", (root / "out").string()});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.output.find("nowhere: not a folder"), std::string::npos) << missing.output;
    GraderRun const inside = run_grader({"batch", root.string(), "--out", (root / "out").string()});
    EXPECT_EQ(inside.exit_code, 2);
    EXPECT_NE(inside.output.find("must not be inside the class folder"), std::string::npos) << inside.output;
    fs::remove_all(root);
}

// A submission's links would be followed outside the sandbox, where submissions are taken: they
// are not taken.
TEST(Batch, LinksInASubmissionAreNotTaken)
{
    fs::path const root = fresh_folder("links");
    fs::path const oscar = root / "class/oscar";
    fs::create_directories(oscar);
    fs::create_symlink(repository() / "solutions/barycentric.cpp", oscar / "barycentric.cpp");
    fs::create_symlink(repository() / "solutions/shaders", oscar / "shaders");
    fs::copy_file(repository() / "solutions/bresenham.cpp", oscar / "bresenham.cpp");
    fs::path const olga = root / "class/olga";  // 55 links: 50 listed, and the count of the others
    fs::create_directories(olga);
    fs::copy_file(repository() / "solutions/bresenham.cpp", olga / "bresenham.cpp");
    for (int k = 0; k < 55; ++k)
        fs::create_symlink("bresenham.cpp", olga / ("link" + std::to_string(k) + ".cpp"));
    GraderRun const run = run_grader({"batch", (root / "class").string(), "--out", (root / "out").string(), "--exercise",
                                      "barycentric", "--exercise", "phong", "--exercise", "bresenham"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    auto summary = read_summary(root / "out/summary.csv");
    EXPECT_EQ(summary["oscar"]["barycentric"], "0");
    EXPECT_EQ(summary["oscar"]["phong"], "0");
    EXPECT_NE(summary["oscar"]["bresenham"], "0") << "his own file is graded";
    nlohmann::json const taken = read_json(root / "out/students/oscar/taken.json");
    EXPECT_NE(taken["missing"].dump().find("barycentric.cpp"), std::string::npos) << taken;
    EXPECT_NE(taken["missing"].dump().find("shaders/phong.glsl"), std::string::npos) << taken;
    EXPECT_EQ(taken["passed_over"], nlohmann::json({"barycentric.cpp (a symbolic link)", "shaders (a symbolic link)"}))
        << taken;
    EXPECT_NE(summary["oscar"]["problems"].find("files skipped: barycentric.cpp (a symbolic link)"), std::string::npos)
        << summary["oscar"]["problems"];
    nlohmann::json const olgas = read_json(root / "out/students/olga/taken.json")["passed_over"];
    ASSERT_EQ(olgas.size(), 51u) << olgas;
    EXPECT_EQ(olgas.back(), "and 5 more");
    fs::remove_all(root);
}

// Red team 37: a hard-linked file in a tar was dropped without a word. A hard link to an entry the
// archive holds before it is a copy of it (its bytes counted again against the archive's bound);
// a symbolic link, or a hard link to what the archive does not hold, is passed over and said.
TEST(Batch, AHardLinkInAnArchiveIsACopyAndALinkPassedOverIsSaid)
{
    fs::path const root = fresh_folder("hard_links");
    fs::path const files = root / "files";
    fs::create_directories(files);
    fs::copy_file(repository() / "solutions/barycentric.cpp", files / "mine.cpp");
    fs::create_hard_link(files / "mine.cpp", files / "barycentric.cpp");
    fs::copy_file(repository() / "solutions/bresenham.cpp", files / "bresenham.cpp");
    fs::create_symlink("bresenham.cpp", files / "scanline.cpp");
    fs::create_directories(root / "class");
    auto const tar = [&](const fs::path& archive, std::vector<std::string> entries, std::string what = "-cz") {
        SpawnOptions options;
        options.argv = {"/usr/bin/tar", what, "-f", archive.string(), "-C", files.string()};
        options.argv.insert(options.argv.end(), entries.begin(), entries.end());
        options.environment = minimal_environment();
        CommandResult const made = run_command(options, 60, 1 << 20);
        ASSERT_TRUE(made.succeeded()) << made.output;
    };
    tar(root / "class/eve.tar.gz", {"mine.cpp", "barycentric.cpp", "bresenham.cpp", "scanline.cpp"});
    GraderRun const run = run_grader({"batch", (root / "class").string(), "--out", (root / "out").string(), "--exercise",
                                      "barycentric", "--exercise", "scanline", "--sandbox", "off"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    auto summary = read_summary(root / "out/summary.csv");
    EXPECT_NE(summary["eve"]["barycentric"], "0") << "the hard link's file is hers";
    EXPECT_EQ(summary["eve"]["scanline"], "0");
    nlohmann::json const taken = read_json(root / "out/students/eve/taken.json");
    EXPECT_EQ(taken["passed_over"], nlohmann::json({"scanline.cpp (a symbolic link)"})) << taken;
    std::string const page = read_file(root / "out/students/eve/index.html");
    EXPECT_NE(page.find("<code>scanline.cpp (a symbolic link)</code>"), std::string::npos);

    // a hard link to a file the archive does not hold: passed over, named
    tar(root / "dangling.tar", {"mine.cpp", "barycentric.cpp"}, "-c");
    tar(root / "dangling.tar", {"mine.cpp"}, "--delete");  // barycentric.cpp stays, a link to mine.cpp
    std::vector<std::string> const passed = unpack_archive(root / "dangling.tar", root / "dangling");
    EXPECT_EQ(passed, std::vector<std::string>{"barycentric.cpp (a hard link to mine.cpp, which the archive does not hold before it)"});
    EXPECT_FALSE(fs::exists(root / "dangling/barycentric.cpp"));
    std::vector<std::string> many = {"mine.cpp"};  // and a list that stays short however many there are
    for (int k = 0; k < 60; ++k) {
        fs::create_hard_link(files / "mine.cpp", files / ("copy" + std::to_string(k) + ".cpp"));
        many.push_back("copy" + std::to_string(k) + ".cpp");
    }
    tar(root / "many.tar", many, "-c");
    tar(root / "many.tar", {"mine.cpp"}, "--delete");
    std::vector<std::string> const listed = unpack_archive(root / "many.tar", root / "many");
    ASSERT_EQ(listed.size(), 51u);
    EXPECT_EQ(listed.back(), "and 10 more");
    tar(root / "twice.tar", {"mine.cpp"}, "-c");  // red team 40: an entry given twice, the second silently taken
    tar(root / "twice.tar", {"bresenham.cpp"}, "-r");
    tar(root / "twice.tar", {"--transform=s/bresenham/mine/", "bresenham.cpp"}, "-r");
    EXPECT_EQ(unpack_archive(root / "twice.tar", root / "twice"),
              std::vector<std::string>{"mine.cpp (given twice in the archive: the last one is taken)"});
    EXPECT_EQ(read_file(root / "twice/mine.cpp"), read_file(files / "bresenham.cpp"));
    fs::create_directories(root / "many_class");
    fs::copy_file(root / "many.tar", root / "many_class/frank.tar");
    GraderRun const many_run = run_grader({"batch", (root / "many_class").string(), "--out", (root / "many_out").string(),
                                           "--exercise", "barycentric", "--sandbox", "off"});
    ASSERT_EQ(many_run.exit_code, 0) << many_run.output;
    nlohmann::json const frank = read_json(root / "many_out/students/frank/taken.json");
    ASSERT_EQ(frank["passed_over"].size(), 51u);
    EXPECT_EQ(frank["passed_over"].back(), "and 10 more") << "the count last, as the list says it";

    // links to one large file count its bytes each time: 9 links of 8 MiB unpack to more than 64 MiB
    write_file(files / "large.cpp", std::string(std::size_t(8) << 20, 'x'));
    std::vector<std::string> entries = {"large.cpp"};
    for (int k = 0; k < 9; ++k) {
        fs::create_hard_link(files / "large.cpp", files / ("link" + std::to_string(k) + ".cpp"));
        entries.push_back("link" + std::to_string(k) + ".cpp");
    }
    tar(root / "links.tar.gz", entries);
    try {
        unpack_archive(root / "links.tar.gz", root / "links");
        ADD_FAILURE() << "72 MiB unpacked through hard links";
    } catch (std::runtime_error const& e) {
        EXPECT_NE(std::string(e.what()).find("more than 64 MiB"), std::string::npos) << e.what();
    }
    fs::remove_all(root);
}

// The class report, opened as an instructor would: in a browser, offline, every image loaded; and
// a student's own page and charts.
TEST(Batch, TheClassReportOpensInABrowser)
{
    fs::path const chromium = "/usr/bin/chromium-headless-shell";
    if (!fs::exists(chromium)) {
        if (std::getenv("GRADER_REQUIRE_CHROMIUM"))
            FAIL() << chromium << " is missing (Debian's chromium-headless-shell; .ci/run installs it)";
        GTEST_SKIP() << "needs Debian's chromium-headless-shell";
    }
    fs::path const root = fresh_folder("browser");
    fs::create_directories(root / "class");
    fs::copy(repository() / "solutions", root / "class/alice", fs::copy_options::recursive);
    fs::copy(repository() / "exercises", root / "class/bob", fs::copy_options::recursive);
    fs::copy(repository() / "solutions", root / "class/carol", fs::copy_options::recursive);
    fs::remove(root / "class/carol/shaders/phong.glsl");
    GraderRun const run =
        run_grader({"batch", (root / "class").string(), "--out", (root / "out").string(), "--exercise", "phong"});
    ASSERT_EQ(run.exit_code, 0) << run.output;

    // the students' table filtered as a link asks (its script ran): by problem, by exercise
    for (auto const& [filter, shown] : {std::pair{"", "3"}, std::pair{"#problem=files%20missing", "1"},
                                        std::pair{"#exercise=phong", "2"}, std::pair{"#problem=timed%20out", "0"}}) {
        SpawnOptions browse;
        browse.argv = {chromium.string(), "--no-sandbox", "--disable-gpu", "--virtual-time-budget=5000", "--dump-dom",
                       "file://" + (root / "out/index.html").string() + filter};
        browse.environment = minimal_environment();
        CommandResult const dumped = run_command(browse, 60, 8 << 20);
        ASSERT_TRUE(dumped.succeeded()) << dumped.output;
        EXPECT_NE(dumped.output.find(std::string("data-shown=\"") + shown + "\""), std::string::npos)
            << filter << ": " << shown << " rows shown\n" << dumped.output.substr(0, 4000);
    }

    // and bob's own page, from grader grade, and his charts' page
    GraderRun const own = run_grader({"grade", "--source", (root / "class/bob").string(), "--exercise", "phong",
                                      "--out", (root / "own").string()});
    ASSERT_EQ(own.exit_code, 0) << own.output;
    GraderRun const charts = run_grader({"chart", "--source", (root / "class/bob").string(), "--family", "barycentric",
                                         "--out", (root / "charts").string()});
    ASSERT_EQ(charts.exit_code, 0) << charts.output;
    for (std::string const page : {"out/index.html", "out/students/bob/index.html", "own/index.html", "charts/index.html"}) {
        SpawnOptions browse;
        browse.argv = {chromium.string(), "--no-sandbox", "--disable-gpu", "--window-size=1200,900",
                       "--virtual-time-budget=5000", "--screenshot=" + (root / "shot.png").string(),
                       "--dump-dom", "file://" + (root / page).string()};
        browse.environment = minimal_environment();
        CommandResult const shown = run_command(browse, 60, 8 << 20);
        ASSERT_TRUE(shown.succeeded()) << shown.output;
        EXPECT_NE(shown.output.find("data-broken-images=\"0\""), std::string::npos) << page << ":\n" << shown.output;
        if (page != "out/index.html")
            EXPECT_EQ(shown.output.find("data-images=\"0\""), std::string::npos) << page << ": bob's failed renders are shown";
        ASSERT_TRUE(fs::exists(root / "shot.png")) << shown.output;
        EXPECT_GT(fs::file_size(root / "shot.png"), 10000u) << "a page with tables and a chart, not a blank one";
        fs::remove(root / "shot.png");
    }
    fs::remove_all(root);
}


// The pages are filled from templates that escape by default: what a student wrote (here a
// compiler error quoting their line) shows as text, never as markup; the title is grader.json's course.
TEST(Batch, ThePagesShowWhatStudentsWroteAsText)
{
    fs::path const root = fresh_folder("escaping");
    fs::create_directories(root / "class");
    fs::copy(repository() / "exercises", root / "class/mallory", fs::copy_options::recursive);
    write_file(root / "class/mallory/bresenham.cpp", "#error <img src=x onerror=alert(1)> & \"quoted\"\n");
    GraderRun const run = run_grader({"batch", (root / "class").string(), "--out", (root / "out").string(),
                                      "--exercise", "bresenham", "--sandbox", "off"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::string const page = read_file(root / "out/students/mallory/index.html");
    EXPECT_EQ(page.find("<img src=x"), std::string::npos) << "the student's markup reached the page:\n" << page;
    EXPECT_NE(page.find("&lt;img src=x onerror=alert(1)&gt; &amp; &quot;quoted&quot;"), std::string::npos) << page;
    std::string const course = nlohmann::json::parse(read_file(repository() / "grader.json"))["course"];
    std::string const index = read_file(root / "out/index.html");
    EXPECT_NE(index.find("<title>" + course.substr(0, course.find('\'')) ), std::string::npos) << index.substr(0, 400);
    fs::remove_all(root);
}


// dup/, dup.zip and dup-2/, and two names that a folder name cannot keep apart: each is graded,
// under a name of its own that does not depend on the others.
TEST(Batch, EverySubmissionGetsANameOfItsOwn)
{
    fs::path const root = fresh_folder("names");
    fs::path const class_folder = root / "class";
    std::string const stub = read_file(repository() / "exercises/barycentric.cpp");
    for (std::string const folder : {"dup", "dup-2", "b\xe9" "a", "b?a"}) {
        fs::create_directories(class_folder / folder);
        write_file(class_folder / folder / "barycentric.cpp", stub);
    }
    write_archive(class_folder / "dup.zip", {{"barycentric.cpp", stub}}, ArchiveFormat::zip);
    GraderRun const run = run_grader({"batch", class_folder.string(), "--out", (root / "out").string(), "--exercise",
                                      "barycentric", "--sandbox", "off"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    std::set<std::string> names;
    nlohmann::json const summary = read_json(root / "out/summary.json");
    for (auto const& s : summary["students"]) {
        EXPECT_FALSE(s["failed"].get<bool>()) << s.dump();
        names.insert(s["student"].get<std::string>());
    }
    EXPECT_EQ(names.size(), 5u) << run.output;
    for (char const* kept : {"dup", "dup-2", "dup.zip"})
        EXPECT_TRUE(names.count(kept)) << kept << " in\n" << run.output;

    // A folder named as another's name was made ("b?a" took a fingerprint): each still has its
    // own name, folder and score, the solution's marks going to its author only.
    std::string made;
    for (std::string const& name : names)
        if (name.rfind("b_a-", 0) == 0)
            made = name;
    ASSERT_FALSE(made.empty()) << run.output;
    fs::create_directories(class_folder / made);
    write_file(class_folder / made / "barycentric.cpp", stub);
    write_file(class_folder / "b?a" / "barycentric.cpp", read_file(repository() / "solutions/barycentric.cpp"));
    GraderRun const again = run_grader({"batch", class_folder.string(), "--out", (root / "again").string(), "--exercise",
                                        "barycentric", "--sandbox", "off"});
    ASSERT_EQ(again.exit_code, 0) << again.output;
    std::map<std::string, double> scores;
    nlohmann::json const again_summary = read_json(root / "again/summary.json");
    for (auto const& s : again_summary["students"])
        scores[s["student"].get<std::string>()] = s["score"].get<double>();
    EXPECT_EQ(scores.size(), 6u) << again.output;
    EXPECT_EQ(scores[made], 0) << made << " is the stub named as another's name";
    int full = 0;
    for (auto const& [name, score] : scores)
        full += score > 0;
    EXPECT_EQ(full, 1) << again.output;
    fs::remove_all(root);
}


// Red team 37: names were given from the class folder of each run alone, so a new folder `dave_`
// took the name, the folder and the history of an earlier `dave ` (whose space a folder name
// cannot keep), who came back "new" under a fingerprinted name. A student keeps their name and
// their results whoever comes or goes, and no one is given a folder that was another's.
TEST(Batch, AStudentKeepsTheirNameWhoeverComesOrGoes)
{
    fs::path const root = fresh_folder("kept_names");
    fs::path const class_folder = root / "class", out = root / "out";
    std::string const stub = read_file(repository() / "exercises/barycentric.cpp");
    std::string const solution = read_file(repository() / "solutions/barycentric.cpp");
    fs::create_directories(class_folder / "dave ");
    write_file(class_folder / "dave " / "barycentric.cpp", solution);
    auto const grade = [&] {
        GraderRun const run = run_grader({"batch", class_folder.string(), "--out", out.string(), "--exercise",
                                          "barycentric", "--sandbox", "off"});
        EXPECT_EQ(run.exit_code, 0) << run.output;
        std::map<std::string, nlohmann::json> by_source;  // the entry of the class folder -> its student
        nlohmann::json const summary = read_json(out / "summary.json");
        for (auto const& s : summary["students"])
            by_source[fs::path(s["source"].get<std::string>()).filename().string()] = s;
        return by_source;
    };
    auto first = grade();
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first["dave "]["student"], "dave_");
    double const full = first["dave "]["score"].get<double>();
    ASSERT_GT(full, 0);

    fs::create_directories(class_folder / "dave_");  // a newcomer whose name is the one dave had
    write_file(class_folder / "dave_" / "barycentric.cpp", stub);
    auto second = grade();
    ASSERT_EQ(second.size(), 2u);
    EXPECT_EQ(second["dave "]["student"], "dave_");
    EXPECT_EQ(second["dave "]["state"], "unchanged");
    EXPECT_EQ(second["dave "]["score"].get<double>(), full);
    std::string const newcomer = second["dave_"]["student"].get<std::string>();
    EXPECT_NE(newcomer, "dave_");
    EXPECT_EQ(second["dave_"]["state"], "new");
    EXPECT_EQ(second["dave_"]["score"].get<double>(), 0);

    fs::remove_all(class_folder / "dave ");  // dave leaves: his name is no one else's
    auto third = grade();
    ASSERT_EQ(third.size(), 1u);
    EXPECT_EQ(third["dave_"]["student"], newcomer);
    EXPECT_EQ(third["dave_"]["state"], "unchanged");
    EXPECT_EQ(third["dave_"]["score"].get<double>(), 0);

    fs::create_directories(class_folder / "dave ");  // and comes back with his files, as himself
    write_file(class_folder / "dave " / "barycentric.cpp", solution);
    auto fourth = grade();
    EXPECT_EQ(fourth["dave "]["student"], "dave_");
    EXPECT_EQ(fourth["dave "]["state"], "unchanged");
    EXPECT_EQ(fourth["dave_"]["student"], newcomer);

    fs::remove_all(class_folder / "dave ");  // the same files as an archive: the same student
    write_archive(class_folder / "dave .zip", {{"barycentric.cpp", solution}}, ArchiveFormat::zip);
    auto fifth = grade();
    EXPECT_EQ(fifth["dave .zip"]["student"], "dave_");
    EXPECT_EQ(fifth["dave .zip"]["state"], "unchanged");
    EXPECT_EQ(fifth["dave_"]["student"], newcomer);
    fs::remove_all(root);
}

// Red team 38: a name that is not UTF-8 (a Latin-1 "jos\xe9") came back from taken.json with U+FFFD
// in place of its byte, so it never matched its entry again (a new name each run) and an entry
// named with U+FFFD took its folder and history; in a shard, and where the output folder holds a
// FIFO or a link in a student's place, names were given that were another's, or the batch hung.
TEST(Batch, NoNameInTheOutputFolderIsGivenToAnotherStudent)
{
    fs::path const root = fresh_folder("odd_names");
    fs::path const class_folder = root / "class", out = root / "out";
    std::string const stub = read_file(repository() / "exercises/barycentric.cpp");
    std::string const solution = read_file(repository() / "solutions/barycentric.cpp");
    std::string const latin1 = "jos\xe9", replaced = "jos\xef\xbf\xbd";
    for (std::string const& name : {latin1, std::string("bob"), std::string("carol")}) {
        fs::create_directories(class_folder / name);
        write_file(class_folder / name / "barycentric.cpp", solution);
    }
    auto const grade = [&](const fs::path& into, std::vector<std::string> more = {}) {
        std::vector<std::string> arguments = {"batch", class_folder.string(), "--out", into.string(), "--exercise",
                                              "barycentric", "--sandbox", "off"};
        arguments.insert(arguments.end(), more.begin(), more.end());
        GraderRun const run = run_grader(arguments);
        EXPECT_EQ(run.exit_code, 0) << run.output;
        std::map<std::string, std::pair<std::string, std::string>> by_entry;  // entry -> (name, state)
        nlohmann::json const summary = read_json(into / "summary.json");
        for (auto const& s : summary["students"]) {
            std::string const name = s["student"].get<std::string>();
            std::string const entry = read_json(into / "students" / name / "taken.json")["entry"].get<std::string>();
            by_entry[entry] = {name, s["state"].get<std::string>()};
        }
        return by_entry;
    };
    auto const hex = [](const std::string& bytes) {
        std::string h;
        for (unsigned char c : bytes)
            h += "0123456789abcdef"[c >> 4], h += "0123456789abcdef"[c & 15];
        return h;
    };
    auto const first = grade(out);
    ASSERT_EQ(first.size(), 3u);
    std::string const jose = first.at(hex(latin1)).first;
    auto const again = grade(out);
    EXPECT_EQ(again.at(hex(latin1)).first, jose) << "the same name run after run";
    EXPECT_EQ(again.at(hex(latin1)).second, "unchanged");

    fs::create_directories(class_folder / replaced);  // a newcomer whose name reads as José's in JSON
    write_file(class_folder / replaced / "barycentric.cpp", stub);
    auto const third = grade(out);
    EXPECT_EQ(third.at(hex(latin1)).first, jose);
    EXPECT_EQ(third.at(hex(latin1)).second, "unchanged");
    EXPECT_NE(third.at(hex(replaced)).first, jose);
    EXPECT_EQ(third.at(hex(replaced)).second, "new");

    // the output folder damaged: a FIFO for bob's taken.json, a link in carol's place
    fs::remove(out / "students/bob/taken.json");
    ASSERT_EQ(mkfifo((out / "students/bob/taken.json").c_str(), 0600), 0);
    fs::create_directories(root / "elsewhere");
    fs::rename(out / "students/carol", root / "carol-was");
    fs::create_directory_symlink(root / "elsewhere", out / "students/carol");
    auto const damaged = grade(out);
    EXPECT_NE(damaged.at(hex("carol")).first, "carol") << "a link is no student's folder";
    EXPECT_TRUE(fs::is_empty(root / "elsewhere")) << "nothing written through the link";
    EXPECT_EQ(damaged.at(hex("bob")).first, "bob") << "a FIFO is no taken.json, and hangs nothing";

    // a shard: dave's name, which a folder cannot keep, is not given to the newcomer dave_
    fs::path const shard_class = root / "shard_class", shard_out = root / "shard";
    fs::create_directories(shard_class / "dave ");
    write_file(shard_class / "dave " / "barycentric.cpp", solution);
    GraderRun const one = run_grader({"batch", shard_class.string(), "--out", shard_out.string(), "--exercise",
                                      "barycentric", "--sandbox", "off", "--shard", "1/2"});
    ASSERT_EQ(one.exit_code, 0) << one.output;
    ASSERT_TRUE(fs::exists(shard_out / "students/dave_/taken.json")) << one.output;
    fs::create_directories(shard_class / "dave_");  // named from the class alone, the newcomer is dave_, in part 1
    write_file(shard_class / "dave_" / "barycentric.cpp", stub);
    GraderRun const two = run_grader({"batch", shard_class.string(), "--out", shard_out.string(), "--exercise",
                                      "barycentric", "--sandbox", "off", "--shard", "1/2"});
    ASSERT_EQ(two.exit_code, 0) << two.output;
    nlohmann::json const shard_summary = read_json(shard_out / "summary.json");
    ASSERT_EQ(shard_summary["students"].size(), 1u) << two.output;
    EXPECT_EQ(fs::path(shard_summary["students"][0]["source"].get<std::string>()).filename(), "dave_");
    EXPECT_NE(shard_summary["students"][0]["student"], "dave_") << "the folder dave_ is dave's";
    EXPECT_EQ(shard_summary["students"][0]["state"], "new");

    // a link in the class folder is not followed
    fs::create_directory_symlink(repository() / "solutions", class_folder / "linked");
    GraderRun const linked = run_grader({"batch", class_folder.string(), "--out", (root / "linked_out").string(),
                                         "--exercise", "barycentric", "--sandbox", "off"});
    EXPECT_EQ(linked.exit_code, 0) << linked.output;
    EXPECT_NE(linked.output.find("not a submission (a link in the class folder is not followed): linked\n"), std::string::npos)
        << linked.output;
    EXPECT_FALSE(fs::exists(root / "linked_out/students/linked"));
    fs::remove_all(root);
}

// A folder nested 1,500 deep, graded with 256 open files allowed, and an archive entry whose
// path is longer than the file system allows: the submission is graded, what it holds deeper
// than a submission's files is passed over, and no message is longer than a line or two.
TEST(Batch, NestingAndLongNamesStopNothing)
{
    fs::path const root = fresh_folder("nesting");
    fs::path const class_folder = root / "class";
    std::string const solution = read_file(repository() / "solutions/barycentric.cpp");
    fs::path deep = class_folder / "deep";
    fs::create_directories(deep);
    write_file(deep / "barycentric.cpp", solution);
    int folder = open(deep.c_str(), O_DIRECTORY | O_CLOEXEC);  // a folder at a time: the whole path is too long
    for (int k = 0; k < 1500 && folder >= 0; ++k) {
        mkdirat(folder, "d", 0755);
        int const inner = openat(folder, "d", O_DIRECTORY | O_CLOEXEC);
        close(folder);
        folder = inner;
    }
    ASSERT_GE(folder, 0);
    close(openat(folder, "notes.txt", O_CREAT | O_WRONLY | O_CLOEXEC, 0644));
    close(folder);
    std::string long_name;
    for (int k = 0; k < 2100; ++k)
        long_name += "a/";
    write_archive(class_folder / "long.zip", {{"barycentric.cpp", solution}, {long_name + "x.cpp", "int x;"}}, ArchiveFormat::zip);
    ScriptRun const run = run_script({"/bin/sh", "-c", "ulimit -n 256 && exec \"$0\" \"$@\"", grader_path().string(),
                                      "batch", class_folder.string(), "--out", (root / "out").string(), "--exercise",
                                      "barycentric", "--sandbox", "off"},
                                     {}, 300);
    ASSERT_TRUE(run.succeeded) << run.output;
    nlohmann::json const summary = read_json(root / "out/summary.json");
    ASSERT_EQ(summary["students"].size(), 2u) << run.output;
    for (auto const& s : summary["students"]) {
        EXPECT_FALSE(s["failed"].get<bool>()) << s.dump();
        EXPECT_EQ(s["exercises"]["barycentric"]["score"], s["exercises"]["barycentric"]["max_score"]) << s.dump().substr(0, 2000);
        EXPECT_LT(s.dump().size(), 4000u) << "a message as long as the path";
    }
    run_script({"/bin/rm", "-rf", root.string()}, {}, 60);  // rm goes folder by folder
}


// A student's files that cannot be written (as a full disk would refuse them), before the grading
// and during it: that student is not graded and says why; the others are graded; the batch's exit
// status says something failed.
TEST(Batch, AFailedWriteCostsOneStudent)
{
    fs::path const root = fresh_folder("failed-write");
    fs::path const class_folder = root / "class", out = root / "out";
    for (char const* student : {"alice", "carol", "dave"}) {
        fs::create_directories(class_folder / student);
        fs::copy_file(repository() / "solutions/barycentric.cpp", class_folder / student / "barycentric.cpp");
    }
    fs::create_directories(out / "students/carol/taken.json");  // a folder where its file goes
    fs::create_directories(out / "students/dave/key.json/kept");  // a folder it cannot replace
    GraderRun const run = run_grader({"batch", class_folder.string(), "--out", out.string(), "--exercise", "barycentric",
                                      "--sandbox", "off"});
    EXPECT_NE(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("not graded: carol: its files could not be taken: cannot write"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("dave: FAILED"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("key.json"), std::string::npos) << run.output;
    nlohmann::json const summary = read_json(out / "summary.json");
    std::map<std::string, nlohmann::json> by_name;
    for (auto const& s : summary["students"])
        by_name[s["student"]] = s;
    ASSERT_EQ(by_name.size(), 3u) << run.output;
    EXPECT_EQ(by_name["alice"]["score"], 25) << by_name["alice"].dump();
    EXPECT_TRUE(by_name["carol"]["failed"].get<bool>());
    EXPECT_TRUE(by_name["dave"]["failed"].get<bool>());
    fs::remove_all(root);
}

}  // namespace
}  // namespace grader::testing

namespace grader::testing {
namespace {

// The class on the chart, end to end: a batch's speed.html places the reference handed in at its
// own speed and the stub in the untimed column; `grader class-chart --anonymous` names nobody.
TEST(Batch, TheSpeedChartPlacesEachStudentAndCanHideThem)
{
    fs::path const class_folder = fresh_folder("speed-class");
    fs::copy(repository() / "exercises", class_folder / "stub_student", fs::copy_options::recursive);
    fs::copy(repository() / "exercises", class_folder / "ref_student", fs::copy_options::recursive);
    fs::copy(repository() / "solutions" / "bresenham.cpp", class_folder / "ref_student" / "bresenham.cpp",
             fs::copy_options::overwrite_existing);
    fs::path const out = fresh_folder("speed-out");
    GraderRun const run = run_grader({"batch", class_folder.string(), "--out", out.string(), "--exercise", "bresenham",
                                      "--no-similarity"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    nlohmann::json const summary = nlohmann::json::parse(read_file(out / "summary.json"));
    nlohmann::json const& ref_speed = summary["students"][0]["exercises"]["bresenham"]["speed"]["speed"];
    ASSERT_EQ(summary["students"][0]["student"], "ref_student");
    ASSERT_TRUE(ref_speed["ratio"].is_number()) << ref_speed.dump();
    EXPECT_GT(ref_speed["ratio"].get<double>(), 0.3);
    EXPECT_LT(ref_speed["ratio"].get<double>(), 3.0) << "the reference against itself";
    EXPECT_TRUE(summary["students"][1]["exercises"]["bresenham"]["speed"]["speed"]["ratio"].is_null())
        << "the stub draws no right line: not timed";

    std::string const page = read_file(out / "speed.html");
    EXPECT_NE(page.find("data-points=\"2\""), std::string::npos);
    EXPECT_NE(page.find("1 timed; 1 not timed"), std::string::npos);
    EXPECT_NE(page.find("<title>ref_student: accuracy 100 %, ratio "), std::string::npos);
    EXPECT_NE(page.find("<title>stub_student: accuracy 0 %, not timed"), std::string::npos);
    EXPECT_NE(read_file(out / "index.html").find("<a href=\"speed.html\">Speed against accuracy</a>"), std::string::npos);

    fs::path const shown = fresh_folder("speed-shown") / "show.html";
    GraderRun const anonymous = run_grader({"class-chart", out.string(), "--anonymous", "--out", shown.string()});
    ASSERT_EQ(anonymous.exit_code, 0) << anonymous.output;
    EXPECT_NE(anonymous.output.find("1 speed test charted, pseudonymously"), std::string::npos) << anonymous.output;
    std::string const hidden = read_file(shown);
    EXPECT_EQ(hidden.find("_student"), std::string::npos);
    EXPECT_NE(hidden.find("<title>student 1:"), std::string::npos);
    EXPECT_NE(hidden.find("<title>student 2:"), std::string::npos);
    EXPECT_EQ(run_grader({"class-chart", class_folder.string()}).exit_code, 2) << "a class folder has no summary.json";
}

}  // namespace
}  // namespace grader::testing
