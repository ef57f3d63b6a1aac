// The whole flow on real submissions: the reference solutions earn full marks, the stubs none,
// correct implementations written differently full marks, and the reports have their formats.
#include "support/grader_fixture.hpp"

#include "catalog/catalog.hpp"
#include "images/png_files.hpp"

#include <set>
#include <sstream>
#include "process/process.hpp"
#include "rubric/rubric.hpp"

#include <gtest/gtest.h>

namespace grader::testing {
namespace {

double rubric_total() { return load_rubric(repository() / "grader.json").max_score(); }
double points_of(const std::string& exercise) { return load_rubric(repository() / "grader.json").find(exercise)->max_score(); }

void expect_full_marks(const nlohmann::json& report)
{
    EXPECT_EQ(report["score"], report["max_score"]);
    EXPECT_EQ(report["max_score"], rubric_total());
    for (auto const& e : report["exercises"]) {
        EXPECT_EQ(e["status"], "graded") << e["name"];
        for (auto const& t : e["tests"])
            EXPECT_EQ(t["status"], "passed") << e["name"] << "." << t["name"] << ":\n" << t["output"].get<std::string>();
    }
}

TEST(Grading, SolutionsEarnFullMarks) { expect_full_marks(grade(repository() / "solutions").report); }

TEST(Grading, CorrectImplementationsWrittenDifferentlyEarnFullMarks)
{
    expect_full_marks(grade(alternatives()).report);
}

TEST(Grading, StubsEarnNothingAndDoNotCrash)
{
    nlohmann::json const report = grade(repository() / "exercises").report;
    EXPECT_EQ(report["score"], 0);
    EXPECT_EQ(report["max_score"], rubric_total());
    for (auto const& e : report["exercises"]) {
        EXPECT_EQ(e["status"], "graded") << e["name"];
        for (auto const& t : e["tests"])
            EXPECT_EQ(t["status"], "failed") << e["name"] << "." << t["name"] << ": " << t["output"].get<std::string>();
    }
}

TEST(Grading, ScanlineIsBuiltWithTheReferenceBresenhamAndBarycentricButForItsSpeedTest)
{
    fs::path const submission = copy_of_solutions();
    fs::copy_file(repository() / "exercises/bresenham.cpp", submission / "bresenham.cpp", fs::copy_options::overwrite_existing);
    fs::copy_file(repository() / "exercises/barycentric.cpp", submission / "barycentric.cpp", fs::copy_options::overwrite_existing);
    nlohmann::json const report = grade(submission).report;
    auto const& scanline = exercise_of(report, "scanline");
    // but for its speed test, which times the student's own bresenham() and barycentric()
    double const speed = test_of(report, "scanline", "speed")["max_score"];
    EXPECT_EQ(scanline["score"].get<double>(), scanline["max_score"].get<double>() - speed)
        << "a bug in bresenham must not cost points in scanline's other tests";
    std::string const said = test_of(report, "scanline", "speed")["output"];
    EXPECT_NE(said.find("with your own bresenham() and barycentric()"), std::string::npos) << said;
    EXPECT_EQ(scanline["build"]["reference_dependencies"], nlohmann::json({"bresenham", "barycentric"}));
    EXPECT_EQ(exercise_of(report, "bresenham")["score"], 0);
    fs::remove_all(submission);
}

TEST(Grading, AMissingFileCostsItsExerciseOnly)
{
    fs::path const submission = copy_of_solutions();
    fs::remove(submission / "matrices.cpp");
    nlohmann::json const report = grade(submission).report;
    auto const& matrices = exercise_of(report, "matrices");
    EXPECT_EQ(matrices["status"], "missing");
    EXPECT_EQ(matrices["score"], 0);
    EXPECT_EQ(matrices["message"], "matrices.cpp not found") << "named as the submission names it, no folder of the grader's";
    for (auto const& t : matrices["tests"])
        EXPECT_EQ(t["output"].get<std::string>().find(submission.string()), std::string::npos) << t["output"];
    EXPECT_EQ(report["score"], rubric_total() - 25);
    fs::remove_all(submission);
}

TEST(Grading, OneExerciseAlone)
{
    GraderRun const run = grade(repository() / "solutions", {"bresenham"});
    ASSERT_EQ(run.report["exercises"].size(), 1u);
    EXPECT_EQ(run.report["exercises"][0]["name"], "bresenham");
    EXPECT_EQ(run.report["score"], points_of("bresenham"));
}

TEST(Grading, TheJsonReportHasItsDocumentedFields)
{
    nlohmann::json const report = grade(repository() / "exercises", {"barycentric"}).report;
    for (char const* key : {"score", "max_score", "execution_time", "source", "rubric", "exercises"})
        EXPECT_TRUE(report.contains(key)) << key;
    auto const& e = report["exercises"][0];
    for (char const* key : {"name", "title", "score", "max_score", "status", "message", "build", "run", "tests"})
        EXPECT_TRUE(e.contains(key)) << key;
    auto const& t = e["tests"][0];
    for (char const* key : {"name", "score", "max_score", "status", "output", "visibility", "seconds"})
        EXPECT_TRUE(t.contains(key)) << key;
    // a failed test's output names the input, the expected and the obtained value
    std::string const output = t["output"];
    EXPECT_NE(output.find("barycentric(p="), std::string::npos) << output;
    EXPECT_NE(output.find("expected (1, 0, 0)"), std::string::npos) << output;
    EXPECT_NE(output.find("got      nullopt"), std::string::npos) << output;
}

TEST(Grading, GradescopeResultsAreFlattenedAndNamedByExercise)
{
    fs::path const results = fs::temp_directory_path() / ("gradescope-" + std::to_string(::getpid()) + ".json");
    GraderRun const run = run_grader({"grade", "--source", (repository() / "solutions").string(), "--exercise",
                                      "matrices", "--exercise", "bresenham", "--gradescope", results.string()});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    nlohmann::json const gradescope = nlohmann::json::parse(read_file(results));
    fs::remove(results);
    EXPECT_EQ(gradescope["score"], points_of("bresenham") + points_of("matrices"));
    ASSERT_EQ(gradescope["tests"].size(), 13u + 8u);
    auto const& first = gradescope["tests"][0];
    EXPECT_EQ(first["name"], "bresenham.single_pixel");
    EXPECT_EQ(first["number"], "1.1");
    EXPECT_EQ(first["max_score"], 2);
    EXPECT_EQ(first["status"], "passed");
    EXPECT_EQ(first["visibility"], "visible");
    for (char const* key : {"execution_time", "output", "visibility", "stdout_visibility"})
        EXPECT_TRUE(gradescope.contains(key)) << key;
}

TEST(Grading, HiddenTestsShowInNoLineAStudentSees)
{
    fs::path const folder = fresh_folder("hidden");
    nlohmann::ordered_json rubric = nlohmann::ordered_json::parse(read_file(repository() / "grader.json"));
    rubric["exercises"]["bresenham"]["tests"]["long_lines"]["visibility"] = "hidden";
    write_file(folder / "grader.json", rubric.dump(2));
    GraderRun const run = run_grader({"grade", "--source", (repository() / "solutions").string(), "--exercise",
                                      "bresenham", "--rubric", (folder / "grader.json").string(), "--gradescope",
                                      (folder / "results.json").string()});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    nlohmann::json const gradescope = nlohmann::json::parse(read_file(folder / "results.json"));
    EXPECT_NE(gradescope["output"].get<std::string>().find("bresenham: 19/19 and hidden tests"), std::string::npos)
        << gradescope["output"];
    for (auto const& t : gradescope["tests"])
        EXPECT_EQ(t["visibility"], t["name"] == "bresenham.long_lines" ? "hidden" : "visible") << t["name"];
    fs::remove_all(folder);
}

TEST(Grading, AModifiedHeaderInTheSubmissionIsNotUsedAndTheReportSaysSo)
{
    fs::path const submission = copy_of_solutions();
    write_file(submission / "bresenham.hpp", "#error this header must not be used\n");
    nlohmann::json const report = grade(submission, {"bresenham"}).report;
    fs::remove_all(submission);
    auto const& bresenham = exercise_of(report, "bresenham");
    EXPECT_EQ(bresenham["score"], points_of("bresenham"));
    ASSERT_EQ(bresenham["build"]["notes"].size(), 1u);
    EXPECT_NE(bresenham["build"]["notes"][0].get<std::string>().find("differs from the harness's copy and is not used"),
              std::string::npos);
}

// A student's file is compiled with the quick prelude first (<string> and C++17's special
// mathematical functions left out: build/student_prelude_quick.hpp), and again with the whole one
// where that fails. The grading's toolchain.json marks each prelude's flags with a macro of its
// own (GRADER_QUICK_PRELUDE 1 or 0): a file that asks for 1 shows which is tried first, and one
// with an error gets the whole prelude's messages. A file that names anything the quick one
// leaves out is compiled with the whole prelude alone: it calls std::beta or std::to_string and
// keeps its marks, and its own beta(), tolower() or toupper() does not take the library's place
// where g++ would call the library's (red team 34b: bresenham's pixels moved by one, 0/22; with
// <string> out, <cctype>'s ::tolower(int) against a helper tolower(unsigned)), even with the name
// split by a line splice or made by token pasting (red team 49: `to\<newline>upper`, 0/22); and
// so is a file with a #define before an #include (its macro would reach <cctype> with the quick
// prelude only).
TEST(Grading, AFileIsCompiledWithTheQuickPreludeFirstAndWithTheWholeOneWhereThatFails)
{
    fs::path const marked = fresh_folder("marked-preludes") / "toolchain.json";
    {
        std::ifstream in(toolchain().build_directory / "toolchain.json");
        nlohmann::json flags = nlohmann::json::parse(in);
        flags["compile_flags"].push_back("-DGRADER_QUICK_PRELUDE=1");
        flags["whole_library_compile_flags"].push_back("-DGRADER_QUICK_PRELUDE=0");
        std::ofstream(marked) << flags.dump(1);
    }
    fs::path const submission = copy_of_solutions();
    write_file(submission / "barycentric.cpp",
               read_file(submission / "barycentric.cpp") +
                   "\n#include <cmath>\nnamespace { [[maybe_unused]] double probe() { return std::beta(2.0, 3.0) + "
                   "std::legendre(2, 0.5) + double(std::to_string(7).size()); } }\n");
    write_file(submission / "matrices.cpp", read_file(submission / "matrices.cpp") +
                                                "\nstatic_assert(GRADER_QUICK_PRELUDE == 1, \"the whole prelude first\");\n");
    write_file(submission / "bresenham.cpp",
               "#include <cmath>\nusing namespace std;\nstatic int beta(int, int) { return 0; }\n"
               "static int const shift = 1 - int(beta(1.0, 1.0) + 0.5);  // std::beta(1, 1) is 1\n" +
                   mutate(read_file(submission / "bresenham.cpp"),
                          {{"pixels.push_back({x, y});", "pixels.push_back({x, y + shift});"}}));
    write_file(submission / "tangent_space.cpp",  // ::tolower(65) is 97
               "#include <cstdlib>\nstatic int to\\\nlower(unsigned) { return 0; }\n"
               "namespace { struct Check { Check() { if (to\\  \nlower(65) != 97) std::abort(); } } const check; }\n" +
                   read_file(submission / "tangent_space.cpp"));
    write_file(submission / "uv_grid.cpp",  // ::toupper('a') is 'A'
               "#include <cstdlib>\n#define GRADER_CAT(a, b) a##b\nstatic int GRADER_CAT(to, upper)(long) { return 0; }\n"
               "namespace { struct Check { Check() { if (GRADER_CAT(to, upper)('a') != 'A') std::abort(); } } const check; }\n" +
                   read_file(submission / "uv_grid.cpp"));
    write_file(submission / "scanline.cpp",  // a directive before an #include of <string>'s: the whole prelude alone
               "#define GRADER_BEFORE 1\n#include <cctype>\n#include <cstdlib>\n"
               "namespace { struct Check { Check() { if (GRADER_QUICK_PRELUDE != 0) std::abort(); } } const check; }\n" +
                   read_file(submission / "scanline.cpp"));
    write_file(submission / "normals.cpp", read_file(submission / "normals.cpp") +
                                               "\nstatic_assert(GRADER_QUICK_PRELUDE == 0, \"GRADER_QUICK_MESSAGES\");\n"
                                               "int broken(\n");
    GraderRun const run = run_grader({"grade", "--source", submission.string(), "--exercise", "barycentric", "--exercise",
                                      "matrices", "--exercise", "bresenham", "--exercise", "tangent_space", "--exercise",
                                      "uv_grid", "--exercise", "scanline", "--exercise", "normals"},
                                     {"GRADER_TOOLCHAIN=" + marked.string()});
    fs::remove_all(submission);
    fs::remove_all(marked.parent_path());
    nlohmann::json const& report = run.report;
    ASSERT_FALSE(report.is_null()) << run.output;
    EXPECT_EQ(exercise_of(report, "barycentric")["score"], points_of("barycentric")) << "std::beta: the whole prelude";
    EXPECT_EQ(exercise_of(report, "matrices")["score"], points_of("matrices")) << "the quick prelude first";
    EXPECT_EQ(exercise_of(report, "bresenham")["score"], points_of("bresenham")) << "std::beta, as g++ calls it";
    EXPECT_EQ(exercise_of(report, "tangent_space")["score"], points_of("tangent_space")) << "::tolower, as g++ calls it";
    EXPECT_EQ(exercise_of(report, "uv_grid")["score"], points_of("uv_grid")) << "::toupper, as g++ calls it";
    EXPECT_EQ(exercise_of(report, "scanline")["score"], points_of("scanline")) << "a #define before an #include";
    nlohmann::json const& broken = exercise_of(report, "normals");
    EXPECT_EQ(broken["score"], 0.0);
    std::string const log = broken["build"]["log"];
    EXPECT_NE(log.find("normals.cpp"), std::string::npos) << log;
    EXPECT_NE(log.find("broken"), std::string::npos) << log;
    EXPECT_EQ(log.find("GRADER_QUICK_MESSAGES"), std::string::npos) << "the whole prelude's messages\n" << log;
}

// What the quick prelude leaves out (build/quick_prelude_leaves_out.cpp, asked of the compiler when
// the harness is built, read from toolchain.json): what <string> and the special functions bring
// (names, a function of <cstdio> that <algorithm>'s std::remove now has beside it, macros), and
// nothing that both preludes declare alike (std::swap's extra template takes basic_strings only).
TEST(Grading, TheNamesTheQuickPreludeLeavesOutAreTheWholeOnesOwn)
{
    ASSERT_TRUE(toolchain().quick_prelude_leaves_out) << "toolchain.json lists none";
    std::set<std::string> const& left_out = *toolchain().quick_prelude_leaves_out;
    for (char const* name : {"string", "to_string", "stoi", "getline", "beta", "betaf", "legendre", "riemann_zeta", "tolower",
                             "isdigit", "printf", "FILE", "remove", "EOF", "errno", "__cpp_lib_math_special_functions"})
        EXPECT_TRUE(left_out.count(name)) << name;
    for (char const* name : {"vector", "optional", "swap", "sqrt", "abs", "min", "max", "size", "begin", "sort", "function",
                             "glm", "vec3", "dot", "cross", "normalize", "n", "x", "i", "ex", "size_t", "NULL", "assert"})
        EXPECT_FALSE(left_out.count(name)) << name;
}

// The tool that makes that list, on two preludes of the test's own: a name the whole one alone
// declares, an extra overload of a name both declare, and macros, whether the whole one's alone,
// the quick one's alone, one whose expansion differs, or one of both that expands to a name left out.
TEST(Grading, TheToolListsWhatAQuickPreludeLeavesOut)
{
    fs::path const folder = fresh_folder("prelude-tool");
    std::string const common = "#include <vector>\n#include <optional>\n#include <algorithm>\n#include <cmath>\n"
                               "#define BOTH_TO_STRING(x) std::to_string(x)\n#define BOTH_SAME 3\n";
    write_file(folder / "whole.hpp", common + "#include <string>\n#define DIFFERS 1\n#define WHOLE_ONLY\n");
    write_file(folder / "quick.hpp", "#include <bits/c++config.h>\n#undef _GLIBCXX_USE_STD_SPEC_FUNCS\n" + common +
                                         "#define DIFFERS 2\n#define QUICK_ONLY\n");
    std::vector<std::string> command = {(toolchain().build_directory / "harness/quick_prelude_leaves_out").string(),
                                        (folder / "left_out.txt").string(), (folder / "probes").string(),
                                        (folder / "whole.hpp").string(), (folder / "quick.hpp").string(),
                                        toolchain().compiler.string(), "-std=c++17"};
    SpawnOptions options;
    options.argv = command;
    options.environment = minimal_environment();
    CommandResult const run = run_command(options, 120, 1 << 20);
    ASSERT_TRUE(run.succeeded()) << run.output;
    std::set<std::string> left_out;
    {
        std::istringstream lines(read_file(folder / "left_out.txt"));
        for (std::string line; std::getline(lines, line);)
            left_out.insert(line);
    }
    fs::remove_all(folder);
    for (char const* name : {"string", "to_string", "beta", "remove", "getline", "DIFFERS", "WHOLE_ONLY", "QUICK_ONLY",
                             "BOTH_TO_STRING"})
        EXPECT_TRUE(left_out.count(name)) << name;
    for (char const* name : {"vector", "optional", "sort", "swap", "sqrt", "BOTH_SAME"})
        EXPECT_FALSE(left_out.count(name)) << name;
}

TEST(Grading, TheScoresDoNotDependOnTheNumberOfJobs)
{
    fs::path const source = alternatives();
    auto const statuses = [](const nlohmann::json& report) {
        std::vector<std::string> all;
        for (auto const& e : report["exercises"])
            for (auto const& t : e["tests"])
                all.push_back(e["name"].get<std::string>() + "." + t["name"].get<std::string>() + "=" +
                              t["status"].get<std::string>() + ":" + t["score"].dump() + ":" +
                              (t["name"] == "speed" ? "" : t["output"].get<std::string>()));  // a speed test's times vary
        return all;
    };
    GraderRun const one = run_grader({"grade", "--source", source.string(), "--jobs", "1"});
    GraderRun const four = run_grader({"grade", "--source", source.string(), "--jobs", "4"});
    EXPECT_EQ(statuses(one.report), statuses(four.report));
    EXPECT_EQ(one.report["score"], four.report["score"]);
}

TEST(Grading, EveryOpenGLBackendGradesTheSame)
{
    for (auto const& [backend, name] : {std::pair{"osmesa", "OSMesa"}, std::pair{"egl-surfaceless", "EGL surfaceless"}}) {
        GraderRun const run = run_grader({"grade", "--source", (repository() / "solutions").string(), "--exercise", "phong"},
                                         {std::string("GRADER_GL_BACKEND=") + backend});
        ASSERT_EQ(run.exit_code, 0) << run.output;
        auto const& phong = exercise_of(run.report, "phong");
        EXPECT_EQ(phong["graphics"]["backend"], name);
        EXPECT_EQ(phong["score"], phong["max_score"]) << backend << ":\n" << run.output;
    }
}

TEST(Grading, AShaderWarningIsReportedAgainstTheStudentsLine)
{
    fs::path const submission = copy_of_solutions();
    fs::path const shader = submission / "shaders/phong.glsl";
    write_file(shader, mutate(read_file(shader), {{"    return 1.0 - min(distance / d_att, 1.0);",
                                                   "    float unset;\n    return 1.0 - min(distance / d_att, 1.0) + 0.0 * unset;"}}));
    int line = 0;
    {
        std::istringstream text(read_file(shader));
        int k = 0;
        for (std::string l; std::getline(text, l);)
            if (++k && l.find("0.0 * unset") != std::string::npos)
                line = k;
    }
    GraderRun const run = grade(submission, {"phong"});
    fs::remove_all(submission);
    auto const& phong = exercise_of(run.report, "phong");
    EXPECT_EQ(phong["score"], phong["max_score"]);
    bool found = false;
    for (auto const& d : phong["build"]["diagnostics"])
        found = found || (d["severity"] == "warning" && d["line"] == line &&
                          d["file"] == "shaders/phong.glsl");  // its path in the submission, no folder of the server's
    EXPECT_TRUE(found) << phong["build"]["diagnostics"];
    EXPECT_NE(run.output.find("the compiler's warnings"), std::string::npos) << run.output;
}

// The speed test's ratio moves by a few % from run to run: the same points ten times for the
// reference's code (ratio 1) and for a correct but quadratic one (ratio about 11), whatever else
// the machine runs. (Between the bounds the score can move by a step of 5 % when the machine is
// loaded: build/bench/speed_spread measures it.)
TEST(Grading, TheSpeedTestGivesTheSamePointsOverTenRuns)
{
    fs::path const slow = copy_of_solutions();
    write_file(slow / "bresenham.cpp",
               mutate(read_file(slow / "bresenham.cpp"),
                      {{"        pixels.push_back({x, y});", "        std::vector<glm::ivec2> longer = pixels;\n"
                                                           "        longer.push_back({x, y});\n        pixels = longer;"}}));
    for (fs::path const& source : {repository() / "solutions", slow}) {
        std::set<double> points;
        for (int run = 0; run < 10; ++run)
            points.insert(test_of(grade(source, {"bresenham"}).report, "bresenham", "speed")["score"].get<double>());
        EXPECT_EQ(points.size(), 1u) << source << ": the speed test gave different points";
        EXPECT_EQ(*points.begin(), source == slow ? 0.0 : 2.0) << source;
    }
    fs::remove_all(slow);
}

TEST(Grading, TheReferenceImagesReproduce)
{
    // rendering solutions/ again gives the committed images, pixel for pixel on llvmpipe
    fs::path const out = fs::temp_directory_path() / ("references-" + std::to_string(::getpid()));
    GraderRun const run = run_grader({"references", "--out", out.string()});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    PngFiles const png(GRADER_TEST_PNG_MODULE);
    int compared = 0;
    for (auto const& entry : fs::recursive_directory_iterator(repository() / "reference_images")) {
        if (entry.path().extension() != ".png")
            continue;
        fs::path const fresh = out / fs::relative(entry.path(), repository() / "reference_images");
        ASSERT_TRUE(fs::exists(fresh)) << fresh;
        EXPECT_TRUE(png.read(fresh) == png.read(entry.path())) << entry.path() << " does not reproduce";
        ++compared;
    }
    fs::remove_all(out);
    int render_tests = 0;
    for (ExerciseSpec const& spec : catalog())
        for (std::string const& test : spec.tests)
            render_tests += test.rfind("render_", 0) == 0;
    EXPECT_EQ(compared, render_tests);
}

TEST(Grading, RenderTestsWriteTheirImagesAndListThemInTheReport)
{
    fs::path const out = fs::temp_directory_path() / ("report-images-" + std::to_string(::getpid()));
    GraderRun const run = run_grader({"grade", "--exercise", "phong", "--out", out.string()});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    nlohmann::json const& report = run.report;
    auto const& test = test_of(report, "phong", "render_phong");
    EXPECT_EQ(test["status"], "failed");
    EXPECT_EQ(test["score"], 0);
    auto const& render = test["render"];
    EXPECT_GT(render["failing_fraction"], 0.1) << "the stub's black sphere";
    for (char const* kind : {"student", "reference", "difference"}) {
        fs::path const image = render["images"][kind].get<std::string>();
        EXPECT_TRUE(fs::exists(image)) << image;
    }
    PngFiles const png(GRADER_TEST_PNG_MODULE);
    EXPECT_EQ(png.read(render["images"]["student"].get<std::string>()).width, 64);
    auto const& graphics = exercise_of(report, "phong")["graphics"];
    EXPECT_FALSE(graphics["renderer"].get<std::string>().empty());
    EXPECT_FALSE(graphics["backend"].get<std::string>().empty());
    fs::remove_all(out);
}

}  // namespace
}  // namespace grader::testing
