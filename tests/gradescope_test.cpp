// `grader gradescope-package`, checked as Gradescope would use it: the zip unpacked into
// autograder/source, its setup.sh run (packages present, the grader built from the zip alone),
// then its run_autograder for submissions laid out as students hand them in, and for a grader
// that cannot run: results.json is always written. Slow (a whole build): its own test program.
#include "support/grader_fixture.hpp"

#include "rubric/rubric.hpp"

#include <archive.h>
#include <archive_entry.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <memory>

namespace grader::testing {
namespace {

// name -> permission bits; every file written under `into`
std::map<std::string, int> unpack(const fs::path& zip, const fs::path& into)
{
    std::map<std::string, int> modes;
    std::unique_ptr<archive, int (*)(archive*)> reader(archive_read_new(), archive_read_free);
    archive_read_support_format_zip(reader.get());
    if (archive_read_open_filename(reader.get(), zip.c_str(), 1 << 16) != ARCHIVE_OK)
        throw std::runtime_error("cannot open " + zip.string());
    for (archive_entry* entry; archive_read_next_header(reader.get(), &entry) == ARCHIVE_OK;) {
        std::string const name = archive_entry_pathname(entry);
        modes[name] = int(archive_entry_perm(entry));
        fs::path const file = into / name;
        fs::create_directories(file.parent_path());
        std::ofstream out(file, std::ios::binary);
        char buffer[1 << 16];
        for (la_ssize_t n; (n = archive_read_data(reader.get(), buffer, sizeof buffer)) > 0;)
            out.write(buffer, n);
        out.close();
        fs::permissions(file, fs::perms(modes[name]));
    }
    return modes;
}

// Gradescope's run: the submission in autograder/submission, then results.json
nlohmann::json run_autograder(const fs::path& autograder, const fs::path& submission)
{
    fs::remove_all(autograder / "submission");
    fs::remove_all(autograder / "results");
    fs::copy(submission, autograder / "submission", fs::copy_options::recursive);
    ScriptRun const run = run_script({(autograder / "source/run_autograder").string()},
                                         {"AUTOGRADER_ROOT=" + autograder.string()}, 300);
    EXPECT_TRUE(run.succeeded) << "run_autograder always exits 0:\n" << run.output;
    return nlohmann::json::parse(read_file(autograder / "results/results.json"));
}

TEST(GradescopePackage, BuildsAloneAndGradesWhatStudentsHandIn)
{
    Rubric const rubric = load_rubric(repository() / "grader.json");
    std::size_t tests = 0;
    for (RubricExercise const& e : rubric.exercises)
        tests += e.tests.size();
    fs::path const root = fresh_folder("gradescope");
    // other users may pass through, as through Gradescope's /autograder (the sandbox's users reach
    // the harness's public files), but not list it: the grader inside is found by no one
    fs::permissions(root, fs::perms(0711), fs::perm_options::replace);
    GraderRun const made = run_grader({"gradescope-package", "--out", (root / "autograder.zip").string()});
    ASSERT_EQ(made.exit_code, 0) << made.output;

    fs::path const autograder = root / "autograder";
    std::map<std::string, int> const modes = unpack(root / "autograder.zip", autograder / "source");
    ASSERT_TRUE(modes.count("setup.sh") && modes.count("run_autograder")) << "at the zip's root, where Gradescope looks";
    EXPECT_EQ(modes.at("setup.sh") & 0111, 0111);
    EXPECT_EQ(modes.at("run_autograder") & 0111, 0111);
    EXPECT_EQ(modes.at("grader/setup.sh") & 0111, 0111);
    EXPECT_TRUE(modes.count("grader/grader.json") && modes.count("grader/solutions/scanline.cpp") &&
                modes.count("grader/reference_images/phong/render_flat.png"));
    for (auto const& [name, mode] : modes)
        EXPECT_TRUE(name.rfind("grader/build/", 0) != 0 && name.rfind("grader/tests/", 0) != 0 &&
                    name.find("/.") == std::string::npos)
            << name << " does not belong in the package";

    // Gradescope's image build: setup.sh, from the zip alone
    ScriptRun const setup = run_script({"/bin/bash", (autograder / "source/setup.sh").string()}, {}, 1500);  // a busy 2-core machine: minutes
    ASSERT_TRUE(setup.succeeded) << setup.output;
    ASSERT_TRUE(fs::exists(autograder / "source/grader/build/grader"));

    // a repository with the files in a folder of its own, and a README: full marks
    fs::path const repository_like = fresh_folder("handed-in");
    fs::copy(repository() / "solutions", repository_like / "my-repo", fs::copy_options::recursive);
    write_file(repository_like / "my-repo/README.md", "TP 3\n");
    write_file(autograder / "submission_metadata.json",
               R"({"id": 123, "users": [{"email": "ada@example.org", "id": 7, "name": "Ada"}]})");
    nlohmann::json const full = run_autograder(autograder, repository_like);
    EXPECT_EQ(full["score"], rubric.max_score()) << full.dump(1).substr(0, 3000);
    EXPECT_NE(full["output"].get<std::string>().find("were drawn from ada@example.org"), std::string::npos)
        << "the cases drawn for the student:\n" << full["output"];
    EXPECT_EQ(full["tests"].size(), tests);
    EXPECT_NE(full["output"].get<std::string>().find("Taken from my-repo/"), std::string::npos) << full["output"];
    for (auto const& t : full["tests"])
        EXPECT_EQ(t["status"], "passed") << t["name"];

    // the stubs: nothing
    nlohmann::json const stubs = run_autograder(autograder, repository() / "exercises");
    EXPECT_EQ(stubs["score"], 0);
    EXPECT_EQ(stubs["tests"].size(), tests);

    // nothing handed in: 0, and what is missing
    fs::remove_all(repository_like), fs::create_directories(repository_like);
    write_file(repository_like / "notes.txt", "nothing\n");
    nlohmann::json const empty = run_autograder(autograder, repository_like);
    EXPECT_EQ(empty["score"], 0);
    EXPECT_NE(empty["output"].get<std::string>().find("Missing (their exercises score 0): barycentric.cpp"),
              std::string::npos) << empty["output"];

    // a grader that cannot run still gives Gradescope a results.json, with a message
    fs::rename(autograder / "source/grader/build/grader", autograder / "source/grader/build/grader.moved");
    nlohmann::json const broken = run_autograder(autograder, repository() / "solutions");
    EXPECT_EQ(broken["score"], 0);
    EXPECT_NE(broken["output"].get<std::string>().find("could not grade this submission"), std::string::npos) << broken;
    fs::remove_all(root), fs::remove_all(repository_like);
}

TEST(GradescopePackage, RefusesABrokenRubric)
{
    fs::path const root = fresh_folder("gradescope-rubric");
    write_file(root / "grader.json", R"({"exercises": {"phong": {"tests": {"phong_ambient": {"points": "two"}}}}})");
    GraderRun const made = run_grader(
        {"gradescope-package", "--out", (root / "autograder.zip").string(), "--rubric", (root / "grader.json").string()});
    EXPECT_EQ(made.exit_code, 2);
    EXPECT_NE(made.output.find("points"), std::string::npos) << made.output;
    EXPECT_FALSE(fs::exists(root / "autograder.zip"));
    fs::remove_all(root);
}

}  // namespace
}  // namespace grader::testing
