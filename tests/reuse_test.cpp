// grader grade --reuse: a submission graded again keeps the results of each exercise whose inputs
// did not change (its files, those of the exercises it builds on, its part of the rubric, its seed,
// the grader), nothing run, and grades the others; what cannot be kept is graded.
#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace grader::testing {
namespace {

// graded with --out `out` and --seed, the report kept in out/report.json as a batch keeps it
GraderRun graded(const fs::path& source, const fs::path& out, std::vector<std::string> options = {})
{
    options.insert(options.end(), {"--out", out.string(), "--seed", "erin"});
    GraderRun run = grade(source, {}, options);
    write_file(out / "report.json", run.report.dump());
    return run;
}

std::vector<std::string> kept_exercises(const nlohmann::json& report)
{
    std::vector<std::string> kept;
    for (auto const& e : report["exercises"])
        if (e.value("kept", false))
            kept.push_back(e["name"]);
    return kept;
}

TEST(Reuse, AResubmissionGradesOnlyWhatChanged)
{
    fs::path const submission = copy_of_solutions(), out = fresh_folder("reuse-out"), earlier = fresh_folder("reuse-earlier");
    GraderRun const first = graded(submission, out);
    ASSERT_EQ(first.report["score"], first.report["max_score"]) << first.output;
    EXPECT_TRUE(kept_exercises(first.report).empty());

    // one file changed by a comment, one by a single byte: they are graded again, and scanline,
    // whose speed test runs the student's own bresenham.cpp; the rest is kept, images too
    write_file(submission / "bresenham.cpp", read_file(submission / "bresenham.cpp") + "// handed in again\n");
    std::string matrices = read_file(submission / "matrices.cpp");
    std::size_t const byte = matrices.find("// Exercise");
    ASSERT_NE(byte, std::string::npos);
    matrices[byte + 3] = 'e';  // one byte of a comment
    write_file(submission / "matrices.cpp", matrices);
    fs::remove_all(out / "images/phong/render_flat.student.png");  // phong cannot be kept without it
    GraderRun const second = graded(submission, out, {"--reuse", (out / "report.json").string()});
    EXPECT_EQ(second.report["score"], first.report["score"]) << second.output;
    std::vector<std::string> const kept = kept_exercises(second.report);
    for (auto const& e : second.report["exercises"]) {
        bool const changed = e["name"] == "bresenham" || e["name"] == "matrices" || e["name"] == "scanline" ||
                             e["name"] == "phong";
        EXPECT_EQ(e["kept"], !changed) << e["name"];
        EXPECT_EQ(e["score"], exercise_of(first.report, e["name"])["score"]) << e["name"];
    }
    EXPECT_NE(second.output.find("kept from the earlier report, nothing run"), std::string::npos) << second.output;
    EXPECT_NE(second.output.find("(kept: unchanged since the earlier report)"), std::string::npos) << second.output;
    for (char const* image : {"phong/render_flat.student.png", "uv_grid/render_sphere.difference.png"})
        EXPECT_TRUE(fs::is_regular_file(out / "images" / image)) << image;
    EXPECT_EQ(test_of(second.report, "uv_grid", "render_sphere")["render"]["images"]["student"].get<std::string>().find(out.string()),
              0u) << "a kept render's images are in the new report's folder";
    EXPECT_LT(second.report["execution_time"].get<double>(), first.report["execution_time"].get<double>());

    // kept again from the report that kept them; a wrong bresenham.cpp now is graded, and wrong
    fs::copy_file(repository() / "exercises/bresenham.cpp", submission / "bresenham.cpp",
                  fs::copy_options::overwrite_existing);  // the stub
    GraderRun const third = graded(submission, out, {"--reuse", (out / "report.json").string()});
    EXPECT_EQ(exercise_of(third.report, "bresenham")["kept"], false);
    EXPECT_EQ(exercise_of(third.report, "bresenham")["score"], 0) << third.output;
    EXPECT_EQ(exercise_of(third.report, "uv_grid")["kept"], true);
    EXPECT_EQ(exercise_of(third.report, "matrices")["kept"], true);

    // the rubric's part for uv_grid changed: uv_grid alone is graded again
    nlohmann::ordered_json rubric = nlohmann::ordered_json::parse(read_file(repository() / "grader.json"));
    rubric["exercises"]["uv_grid"]["tests"]["sphere"]["points"] = 5;
    fs::path const changed_rubric = fresh_folder("reuse-rubric") / "grader.json";
    write_file(changed_rubric, rubric.dump(2));
    fs::path const elsewhere = fresh_folder("reuse-elsewhere");  // the kept images are copied there
    GraderRun const fourth =
        graded(submission, elsewhere, {"--reuse", (out / "report.json").string(), "--rubric", changed_rubric.string()});
    EXPECT_EQ(exercise_of(fourth.report, "phong")["kept"], true);
    EXPECT_TRUE(fs::is_regular_file(elsewhere / "images/phong/render_flat.student.png"));
    EXPECT_EQ(test_of(fourth.report, "phong", "render_flat")["render"]["images"]["student"],
              (elsewhere / "images/phong/render_flat.student.png").string());
    EXPECT_EQ(exercise_of(fourth.report, "uv_grid")["kept"], false);
    EXPECT_EQ(test_of(fourth.report, "uv_grid", "sphere")["score"], 5) << fourth.output;
    EXPECT_EQ(exercise_of(fourth.report, "matrices")["kept"], true);
    EXPECT_EQ(exercise_of(fourth.report, "bresenham")["kept"], true) << "the stub, as the third grading graded it";
    EXPECT_EQ(exercise_of(fourth.report, "bresenham")["score"], 0);

    // a report made up (red team 25): images it says are elsewhere are taken from beside it; a test
    // of another name, points that are not the rubric's, a timeout (the machine may have been
    // busy): graded again
    nlohmann::json crafted = fourth.report;
    for (auto& e : crafted["exercises"])
        for (auto& t : e["tests"]) {
            if (t.contains("render"))
                t["render"]["images"] = {{"student", "/etc/hostname"}, {"reference", "/etc/hostname"},
                                         {"difference", "/etc/hostname"}};
            if (e["name"] == "matrices" && t["name"] == "translation")
                t["name"] = "../../../escaped";
            if (e["name"] == "barycentric" && t["name"] == "ray_hits")
                t["max_score"] = t["score"] = 100;
            if (e["name"] == "tangent_space")
                t["status"] = "timeout";
        }
    write_file(elsewhere / "report.json", crafted.dump());
    GraderRun const made_up = graded(submission, out, {"--reuse", (elsewhere / "report.json").string(), "--rubric",
                                                       changed_rubric.string()});
    for (char const* again : {"matrices", "barycentric", "tangent_space"})
        EXPECT_EQ(exercise_of(made_up.report, again)["kept"], false) << again;
    EXPECT_EQ(exercise_of(made_up.report, "phong")["kept"], true);
    EXPECT_EQ(made_up.report["score"], fourth.report["score"]);
    EXPECT_NE(read_file(out / "images/phong/render_flat.student.png"), read_file("/etc/hostname"));
    EXPECT_FALSE(fs::exists(out.parent_path() / "escaped"));

    // another student's report (another seed), or one that does not read: nothing kept but the
    // stub handed out untouched (bresenham.cpp), graded on the public cases under any seed
    GraderRun const other = grade(submission, {}, {"--out", earlier.string(), "--seed", "frank", "--reuse",
                                                   (out / "report.json").string()});
    EXPECT_EQ(kept_exercises(other.report), std::vector<std::string>{"bresenham"}) << other.output;
    write_file(earlier / "report.json", "{\"score\": ");
    GraderRun const unreadable = graded(submission, out, {"--reuse", (earlier / "report.json").string()});
    EXPECT_TRUE(kept_exercises(unreadable.report).empty());
    EXPECT_NE(unreadable.output.find("--reuse: " + (earlier / "report.json").string() + ": not JSON"), std::string::npos)
        << unreadable.output;
    EXPECT_NE(unreadable.output.find("every exercise is graded"), std::string::npos) << unreadable.output;
    fs::path const fifo = earlier / "fifo.json";  // read, it would never end
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    GraderRun const not_a_file = graded(submission, out, {"--reuse", fifo.string(), "--exercise", "barycentric"});
    EXPECT_NE(not_a_file.output.find("not a report (a regular file of at most 64 MiB); every exercise is graded"),
              std::string::npos) << not_a_file.output;
    for (fs::path const& made : {submission, out, earlier, elsewhere, changed_rubric.parent_path()})
        fs::remove_all(made);
}

}  // namespace
}  // namespace grader::testing
