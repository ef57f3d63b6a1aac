// The student's own page from `grader grade` (OUT/index.html), and the same renders in
// Gradescope's results.json: every test, a compile error once, the three images with captions.
#include "support/grader_fixture.hpp"

#include "images/png_files.hpp"
#include "report/reports.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>

namespace grader::testing {
namespace {

TEST(StudentPage, GradeWritesAPageWithEveryTestAndTheRendersSideBySide)
{
    fs::path const root = fresh_folder("student-page");
    fs::copy(repository() / "exercises", root / "mine", fs::copy_options::recursive);
    write_file(root / "mine/barycentric.cpp", read_file(root / "mine/barycentric.cpp") + "\nint broken_here = ;\n");
    fs::path const out = root / "report";
    GraderRun const run = run_grader({"grade", "--source", (root / "mine").string(), "--exercise", "barycentric",
                                      "--exercise", "phong", "--out", out.string(), "--gradescope",
                                      (root / "results.json").string()});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("Page: " + (out / "index.html").string()), std::string::npos) << run.output;
    std::string const page = read_file(out / "index.html");

    // every test of both exercises, by name
    for (auto const& e : run.report["exercises"])
        for (auto const& t : e["tests"])
            EXPECT_NE(page.find("<td class=\"name\">" + t["name"].get<std::string>() + "</td>"), std::string::npos)
                << e["name"] << "." << t["name"];

    // the compile error once, as the compiler printed it, and its exercise's tests not run
    EXPECT_EQ(count_of(page, "int broken_here = ;"), 1u) << page.substr(0, 3000);
    EXPECT_NE(page.find("<pre class=\"build-log\">barycentric.cpp:"), std::string::npos) << "a path of the submission's";
    EXPECT_EQ(page.find(root.string()), std::string::npos) << "no folder of the grader's machine on the page";
    EXPECT_GE(count_of(page, "not run"), run.report["exercises"][0]["tests"].size());

    // each render: three figures with visible captions, whose images open from the page's folder
    std::size_t renders = 0;
    for (auto const& t : run.report["exercises"][1]["tests"])
        renders += t.contains("render");
    ASSERT_GT(renders, 0u);
    for (char const* caption : {"<figcaption>yours</figcaption>", "<figcaption>the reference</figcaption>",
                                "<figcaption>the difference: red fails"})
        EXPECT_EQ(count_of(page, caption), renders) << caption;
    std::regex const image_source("<img src=\"([^\"]+)\"");
    std::set<std::string> sources;
    for (auto it = std::sregex_iterator(page.begin(), page.end(), image_source); it != std::sregex_iterator(); ++it)
        sources.insert((*it)[1]);
    EXPECT_EQ(sources.size(), 3 * renders);
    for (std::string const& source : sources) {
        EXPECT_FALSE(fs::path(source).is_absolute()) << source;
        EXPECT_TRUE(fs::is_regular_file(out / source)) << source;
    }

    // Gradescope: the render tests' outputs are HTML with the images inline; the others text
    nlohmann::json const results = nlohmann::json::parse(read_file(root / "results.json"));
    std::size_t html = 0;
    for (auto const& t : results["tests"]) {
        std::string const name = t["name"], output = t["output"];
        bool const render = name.find(".render_") != std::string::npos;
        EXPECT_EQ(t["output_format"], render ? "html" : "text") << name;
        if (!render)
            continue;
        ++html;
        EXPECT_EQ(count_of(output, "src=\"data:image/png;base64,iVBORw0KGgo"), 3u) << name << ": three PNGs inline";
        EXPECT_EQ(count_of(output, "<figcaption"), 3u) << name;
        EXPECT_EQ(output.rfind("<pre", 0), 0u) << name << ": its message first";
    }
    EXPECT_EQ(html, renders);
    // and the compile error once in the summary, its line quoted and the caret under it
    std::string const summary = results["output"];
    EXPECT_EQ(count_of(summary, "int broken_here = ;"), 1u) << summary;
    EXPECT_NE(summary.find("    |   "), std::string::npos) << summary;
    EXPECT_NE(summary.find("^"), std::string::npos) << summary;
    fs::remove_all(root);
}

// An image over 64 KB (a program that wrote a picture of its own, thousands of pixels wide) is not
// inlined into results.json: the test's output says so, as text.
TEST(StudentPage, GradescopeInlinesNoHugeImage)
{
    fs::path const root = fresh_folder("huge-image");
    Report report;
    ExerciseResult e;
    e.name = "normals";
    TestResult t{"render_sphere", 0, 2, Status::failed, "the image is 4096x4096, not 64x64", Visibility::visible, 0, RenderOutcome{}};
    for (auto [path, size] : {std::pair{&t.render->student_path, 900u << 10}, std::pair{&t.render->reference_path, 3000u},
                              std::pair{&t.render->difference_path, 3000u}}) {
        *path = (root / (std::to_string(size) + ".png")).string();
        write_file(*path, std::string(size, 'x'));
    }
    e.tests = {t};
    report.exercises = {e};
    nlohmann::ordered_json const results = gradescope_report(report);
    auto const& test = results["tests"][0];
    EXPECT_EQ(test["output_format"], "text");
    EXPECT_NE(test["output"].get<std::string>().find("(its images are over 64 KB each: not shown here)"), std::string::npos)
        << test["output"];
    EXPECT_LT(results.dump().size(), 10000u);

    t.render->student_path = t.render->reference_path;  // all small: inlined
    e.tests = {t};
    report.exercises = {e};
    EXPECT_EQ(gradescope_report(report)["tests"][0]["output_format"], "html");
    fs::remove_all(root);
}

// Without --out nothing is written: no page, no images, and Gradescope's outputs stay text.
TEST(StudentPage, NoOutNoPage)
{
    fs::path const root = fresh_folder("no-page");
    GraderRun const run = run_grader({"grade", "--exercise", "phong", "--out", "", "--gradescope",
                                      (root / "results.json").string()});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_EQ(run.output.find("Page:"), std::string::npos) << run.output;
    for (auto const& t : nlohmann::json::parse(read_file(root / "results.json"))["tests"])
        EXPECT_EQ(t["output_format"], "text") << t["name"];
    fs::remove_all(root);
}

}  // namespace
}  // namespace grader::testing
