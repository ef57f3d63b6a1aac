// A class shared between machines: `grader batch --shard i/N` on each, `grader merge` after,
// give the tables one batch gives; the Slurm example runs as written (its array tasks played by
// hand); shards that do not fit together are refused, naming what is wrong.
#include "support/grader_fixture.hpp"


#include <gtest/gtest.h>

namespace grader::testing {
namespace {

std::vector<std::string> const two_exercises = {"--exercise", "barycentric", "--exercise", "phong", "--sandbox", "off"};

// five students, so that the shards differ in size: solutions, stubs, and mixes of the two
fs::path make_small_class(const fs::path& root)
{
    fs::path const class_folder = root / "class";
    fs::create_directories(class_folder);
    for (std::string const student : {"ann", "ben", "cat", "dan", "eve"}) {
        fs::copy(student == "ben" ? repository() / "exercises" : repository() / "solutions", class_folder / student,
                 fs::copy_options::recursive);
    }
    fs::copy_file(repository() / "exercises/shaders/phong.glsl", class_folder / "cat/shaders/phong.glsl",
                  fs::copy_options::overwrite_existing);
    fs::copy_file(repository() / "exercises/barycentric.cpp", class_folder / "eve/barycentric.cpp",
                  fs::copy_options::overwrite_existing);
    return class_folder;
}

GraderRun batch(const fs::path& class_folder, const fs::path& out, std::vector<std::string> more = {})
{
    std::vector<std::string> arguments = {"batch", class_folder.string(), "--out", out.string()};
    arguments.insert(arguments.end(), two_exercises.begin(), two_exercises.end());
    arguments.insert(arguments.end(), more.begin(), more.end());
    return run_grader(arguments);
}

TEST(Shards, MergedTheyGiveWhatOneBatchGives)
{
    fs::path const root = fresh_folder("shards");
    fs::path const class_folder = make_small_class(root);

    GraderRun const whole = batch(class_folder, root / "whole");
    ASSERT_EQ(whole.exit_code, 0) << whole.output;
    GraderRun const first = batch(class_folder, root / "s1", {"--shard", "1/2"});
    ASSERT_EQ(first.exit_code, 0) << first.output;
    EXPECT_NE(first.output.find("3 submissions"), std::string::npos) << first.output;
    GraderRun const second = batch(class_folder, root / "s2", {"--shard", "2/2"});
    ASSERT_EQ(second.exit_code, 0) << second.output;
    EXPECT_NE(second.output.find("2 submissions"), std::string::npos) << second.output;

    GraderRun const merged = run_grader({"merge", (root / "s1").string(), (root / "s2").string(), "--out",
                                         (root / "merged").string()});
    ASSERT_EQ(merged.exit_code, 0) << merged.output;
    EXPECT_EQ(read_file(root / "merged/summary.csv"), read_file(root / "whole/summary.csv"));
    nlohmann::json const summary = nlohmann::json::parse(read_file(root / "merged/summary.json"));
    ASSERT_EQ(summary["students"].size(), 5u);
    EXPECT_EQ(summary["students"][2]["student"], "cat");
    EXPECT_EQ(summary["students"][2]["exercises"]["phong"]["score"], 0);
    EXPECT_EQ(summary["students"][4]["exercises"]["barycentric"]["score"], 0);
    EXPECT_EQ(summary["students"][0]["score"], summary["students"][0]["max_score"]);

    // the merged report stands alone: its images are its own
    fs::remove_all(root / "s1"), fs::remove_all(root / "s2");
    nlohmann::json const ann = nlohmann::json::parse(read_file(root / "merged/students/ann/report.json"));
    std::size_t images = 0;
    for (auto const& e : ann["exercises"])
        for (auto const& t : e["tests"])
            if (t.contains("render"))
                for (auto const& [which, path] : t["render"]["images"].items()) {
                    EXPECT_EQ(path.get<std::string>().rfind((root / "merged/students/ann/images").string(), 0), 0u)
                        << path;
                    EXPECT_TRUE(fs::exists(path.get<std::string>())) << path;
                    ++images;
                }
    EXPECT_GT(images, 0u);
    EXPECT_NE(read_file(root / "merged/index.html").find("students/eve/index.html"), std::string::npos);
    fs::remove_all(root);
}

TEST(Shards, TheSlurmExampleRunsAsWritten)
{
    fs::path const root = fresh_folder("slurm");
    fs::path const class_folder = make_small_class(root);
    fs::path const script = repository() / "deploy/slurm/grade-class.sbatch";
    std::vector<std::string> const environment = {"GRADER=" + grader_path().string(), "SLURM_ARRAY_TASK_COUNT=3",
                                                  "SLURM_CPUS_PER_TASK=2"};
    // the array's tasks, one after the other, with options for grader batch
    for (std::string const task : {"1", "2", "3"}) {
        std::vector<std::string> env = environment;
        env.push_back("SLURM_ARRAY_TASK_ID=" + task);
        std::vector<std::string> argv = {script.string(), class_folder.string(), (root / "graded").string()};
        argv.insert(argv.end(), two_exercises.begin(), two_exercises.end());
        ScriptRun const run = run_script(argv, env, 300);
        ASSERT_TRUE(run.succeeded) << run.output;
        EXPECT_TRUE(fs::exists(root / "graded" / ("shard-" + task) / "summary.csv")) << run.output;
    }
    ScriptRun const merge =
        run_script({script.string(), "--merge", class_folder.string(), (root / "graded").string()}, environment, 300);
    ASSERT_TRUE(merge.succeeded) << merge.output;
    nlohmann::json const summary = nlohmann::json::parse(read_file(root / "graded/summary.json"));
    ASSERT_EQ(summary["students"].size(), 5u);
    EXPECT_EQ(summary["students"][1]["student"], "ben");
    EXPECT_EQ(summary["students"][1]["score"], 0);
    EXPECT_EQ(summary["students"][0]["score"], summary["students"][0]["max_score"]);
    EXPECT_EQ(summary["students"][0]["max_score"], 59) << "barycentric and phong only";

    ScriptRun const no_array = run_script({script.string(), class_folder.string(), (root / "graded").string()},
                                          {"GRADER=" + grader_path().string()}, 60);
    EXPECT_FALSE(no_array.succeeded);
    EXPECT_NE(no_array.output.find("run it as an array job"), std::string::npos) << no_array.output;
    fs::remove_all(root);
}

TEST(Shards, ThoseThatDoNotFitTogetherAreRefused)
{
    fs::path const root = fresh_folder("misfits");
    fs::path const class_folder = make_small_class(root);
    ASSERT_EQ(batch(class_folder, root / "s1", {"--shard", "1/2", "--exercise", "barycentric"}).exit_code, 0);
    ASSERT_EQ(batch(class_folder, root / "whole").exit_code, 0);
    auto const merge = [&](std::vector<std::string> shards) {
        std::vector<std::string> arguments = {"merge"};
        for (std::string const& s : shards)
            arguments.push_back((root / s).string());
        arguments.insert(arguments.end(), {"--out", (root / "merged").string()});
        return run_grader(arguments);
    };
    GraderRun const missing = merge({"s1"});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.output.find("shard 2/2 is missing"), std::string::npos) << missing.output;
    GraderRun const twice = merge({"s1", "s1"});
    EXPECT_EQ(twice.exit_code, 2);
    EXPECT_NE(twice.output.find("shard 1/2 given twice"), std::string::npos) << twice.output;
    GraderRun const mixed = merge({"s1", "whole"});
    EXPECT_EQ(mixed.exit_code, 2);
    EXPECT_NE(mixed.output.find("shards of different batches"), std::string::npos) << mixed.output;
    GraderRun const not_a_batch = merge({"class"});
    EXPECT_EQ(not_a_batch.exit_code, 2);
    EXPECT_NE(not_a_batch.output.find("no summary.json"), std::string::npos) << not_a_batch.output;
    EXPECT_FALSE(fs::exists(root / "merged/students")) << "nothing written when the shards do not fit";
    for (std::string const bad : {"0/2", "3/2", "1/0", "2", "1/2x"}) {
        GraderRun const run = batch(class_folder, root / "bad", {"--shard", bad});
        EXPECT_EQ(run.exit_code, 2) << bad;
        EXPECT_NE(run.output.find("not i/N"), std::string::npos) << run.output;
    }
    fs::remove_all(root);
}

}  // namespace
}  // namespace grader::testing
