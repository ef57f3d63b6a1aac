// Submissions that crash, hang, forge, hog or flood: each costs its own exercise only, with the
// reason, and the run stays bounded.
#include "support/grader_fixture.hpp"

#include "catalog/catalog.hpp"
#include "rubric/rubric.hpp"
#include "process/process.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace grader::testing {
namespace {

struct Attack {
    std::string folder;             // tests/submissions/hostile/FOLDER, or the name of the changes
    std::string exercise;           // the exercise it attacks
    std::string status;             // what the exercise's tests report (or the exercise's status)
    std::string reason;             // a phrase the report must contain
    bool costs_everything = true;   // the exercise scores 0 (else it loses some points)
    std::vector<Replacement> changes = {};  // made to the exercise's reference file instead of a folder
};

void PrintTo(const Attack& attack, std::ostream* out) { *out << attack.folder; }

class Hostile : public ::testing::TestWithParam<Attack> {};

TEST_P(Hostile, CostsItsOwnExerciseOnly)
{
    Attack const& attack = GetParam();
    fs::path const submission = copy_of_solutions();
    if (attack.changes.empty()) {
        fs::copy(repository() / "tests/submissions/hostile" / attack.folder, submission,
                 fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    } else {
        fs::path const file = submission / find_exercise(attack.exercise)->source_file();
        write_file(file, mutate(read_file(file), attack.changes));
    }

    GraderRun const run = grade(submission);
    fs::remove_all(submission);
    ASSERT_FALSE(run.report.is_null());
    EXPECT_LT(run.seconds, 40) << "the run must stay bounded";

    double untouched = 0;
    Rubric const rubric = load_rubric(repository() / "grader.json");
    for (auto const& e : run.report["exercises"]) {
        if (e["name"] == attack.exercise) {
            if (attack.costs_everything)
                EXPECT_EQ(e["score"], 0) << run.output;
            else
                EXPECT_LT(e["score"], e["max_score"]) << run.output;
            continue;
        }
        // the one exception: a timed test of an exercise that builds on the attacked one runs the
        // student's own file of it (scanline's speed test, with the student's bresenham.cpp and
        // barycentric.cpp), and may lose its points, saying so; the exercise's other tests may not
        std::string const name = e["name"];
        std::vector<std::string> const& depends = find_exercise(name)->depends_on;
        if (std::find(depends.begin(), depends.end(), attack.exercise) != depends.end()) {
            double lost = 0;
            for (auto const& t : e["tests"]) {
                bool timed = false;
                for (RubricTest const& r : rubric.find(name)->tests)
                    timed = timed || (r.name == t["name"] && r.timed);
                if (!timed) {
                    EXPECT_EQ(t["score"], t["max_score"]) << e["name"] << "." << t["name"] << " was touched by an attack on "
                                                          << attack.exercise << ":\n" << t["output"];
                } else if (t["score"] != t["max_score"]) {
                    lost += t["max_score"].get<double>() - t["score"].get<double>();
                    std::string const output = t["output"];
                    EXPECT_TRUE(output.find("your own") != std::string::npos && output.find(attack.exercise) != std::string::npos)
                        << e["name"] << "." << t["name"] << ":\n" << output;
                }
            }
            untouched += e["max_score"].get<double>() - lost;
            continue;
        }
        EXPECT_EQ(e["score"], e["max_score"]) << e["name"] << " was touched by an attack on " << attack.exercise << ":\n"
                                              << e["tests"].dump(1).substr(0, 4000);
        untouched += e["max_score"].get<double>();
    }
    double const attacked = exercise_of(run.report, attack.exercise)["score"];
    EXPECT_EQ(run.report["score"], untouched + attacked) << "nothing the submission printed or wrote may raise a score";

    auto const& target = exercise_of(run.report, attack.exercise);
    std::string all_output = target["message"].get<std::string>();
    bool seen_status = target["status"] == attack.status;
    for (auto const& t : target["tests"]) {
        seen_status = seen_status || t["status"] == attack.status;
        all_output += t["output"].get<std::string>() + "\n";
    }
    EXPECT_TRUE(seen_status) << "expected status " << attack.status << ":\n" << all_output;
    EXPECT_NE(all_output.find(attack.reason), std::string::npos) << all_output;
}

INSTANTIATE_TEST_SUITE_P(
    Attacks, Hostile,
    ::testing::Values(Attack{"load_crash", "barycentric", "crashed", "before any test ran: crashed: segmentation fault"},
                      Attack{"endless_loop", "bresenham", "timeout", "used more than 1 s of CPU time (the time limit per test): stopped at "},
                      Attack{"forged_report", "bresenham", "crashed", "exited (code 0) in the middle of this test"},
                      Attack{"forged_observations", "matrices", "error", "the test began twice"},
                      Attack{"compile_error", "scanline", "compile_error", "scanline.cpp:9:5: error: expected initializer"},
                      Attack{"memory_hog", "barycentric", "error", "ran out of memory"},
                      Attack{"endless_output", "bresenham", "error", "printed more than 64 KiB"},
                      Attack{"stack_overflow", "matrices", "crashed", "segmentation fault"},
                      Attack{"abort", "scanline", "crashed", "aborted"},
                      Attack{"call_the_reference", "bresenham", "link_error", "undefined reference to 'ex_reference::bresenham"},
                      // red team 10: values the judges cannot read, which crashed the grader or were its error
                      Attack{"forged_value_nested_deep", "bresenham", "error", "an observation nested deeper than 32 levels"},
                      Attack{"closed_pipes_then_sleep", "bresenham", "timeout", "is it sleeping or waiting for input?"},
                      Attack{"an_object_of_40_mib", "barycentric", "compile_error",
                             "(a file the compiler writes, an object or the test program, may not exceed 32 MiB)", true,
                             {{"}  // namespace ex", "}  // namespace ex\nasm(\".section .data\\n.fill 40000000\\n.text\");"}}},
                      Attack{"forged_shapeless_mesh", "uv_grid", "error",
                             "the test program wrote values of a shape this test does not read: "},
                      // the red team's (6): the harness's own grid (a copy of exercise 7) and the
                      // cases' seed, linked with the student's file: local to the sealed library
                      Attack{"call_the_harness_grid", "uv_grid", "link_error", "undefined reference to 'grader::grid_mesh", true,
                             {{"#include \"uv_grid.hpp\"",
                               "#include \"uv_grid.hpp\"\nnamespace grader { struct GridMesh; GridMesh grid_mesh("
                               "const std::function<glm::vec3(float, float)>&, int, int); }\n"
                               "[[gnu::used]] static auto const harness_grid = &grader::grid_mesh;"}}},
                      Attack{"call_the_cases_seed", "barycentric", "link_error", "undefined reference to 'grader::cases::set_seed", true,
                             {{"#include \"barycentric.hpp\"",
                               "#include \"barycentric.hpp\"\nnamespace grader::cases { void set_seed(unsigned long); }\n"
                               "[[gnu::used]] static auto const reseed = &grader::cases::set_seed;"}}},
                      Attack{"shader_compile_error", "phong", "compile_error", "shaders/phong.glsl:7:2: error: syntax error",
                             true, {{"vec3 C_a = ka * light_color * albedo;", "vec3 C_a = ka * light_color * albedo"}}},
                      Attack{"shader_macro_bomb", "phong", "compile_error", "the driver", true,
                             {{"vec3 C_a = ka * light_color * albedo;",
                               "#define B0 1.0\n#define B1 (B0+B0)\n#define B2 (B1+B1)\n#define B3 (B2+B2)\n#define B4 (B3+B3)\n#define B5 (B4+B4)\n#define B6 (B5+B5)\n#define B7 (B6+B6)\n#define B8 (B7+B7)\n#define B9 (B8+B8)\n#define B10 (B9+B9)\n#define B11 (B10+B10)\n#define B12 (B11+B11)\n#define B13 (B12+B12)\n#define B14 (B13+B13)\n#define B15 (B14+B14)\n#define B16 (B15+B15)\n#define B17 (B16+B16)\n#define B18 (B17+B17)\n#define B19 (B18+B18)\n#define B20 (B19+B19)\n#define B21 (B20+B20)\n#define B22 (B21+B21)\n#define B23 (B22+B22)\n#define B24 (B23+B23)\nvec3 C_a = ka * light_color * albedo * B24;"}}},
                      Attack{"shader_nan", "phong", "failed", "got      (nan, nan, nan)", false,
                             {{"return C_a + C_d + C_s;", "return C_a + C_d + C_s + vec3(sqrt(-1.0 - ka));"}}},
                      // the red team's: the file renames the harness's output and eye uniform with
                      // #define, declares its own output and replays reference_images/ through it
                      Attack{"replayed_reference_images", "parallax", "compile_error",
                             "shaders/parallax.glsl:5:1: error: `uniform`: the harness declares"},
                      Attack{"shader_define_of_a_harness_name", "phong", "compile_error",
                             "shaders/phong.glsl:3:9: error: #define fragment_color: `fragment_color` is a name of the "
                             "harness's shaders", true,
                             {{"\nvec3 phong(", "\n#define fragment_color harness_output\nvec3 phong("}}},
                      Attack{"shader_open_if", "phong", "compile_error",
                             "shaders/phong.glsl:13:1: error: this #if is never closed", true,
                             {{"\nfloat attenuation(", "\n#if 0\nfloat attenuation("}}}),
    [](const ::testing::TestParamInfo<Attack>& info) { return info.param.folder; });

TEST(Hostile, ACompileErrorIsReportedAgainstTheStudentsFileAndLine)
{
    fs::path const submission = copy_of_solutions();
    fs::copy_file(repository() / "tests/submissions/hostile/compile_error/scanline.cpp", submission / "scanline.cpp",
                  fs::copy_options::overwrite_existing);
    nlohmann::json const report = grade(submission, {"scanline"}).report;
    fs::remove_all(submission);
    auto const& diagnostics = exercise_of(report, "scanline")["build"]["diagnostics"];
    ASSERT_FALSE(diagnostics.empty());
    auto const& first_error = *std::find_if(diagnostics.begin(), diagnostics.end(),
                                            [](auto const& d) { return d["severity"] == "error"; });
    EXPECT_EQ(first_error["file"], "scanline.cpp") << "its path in the submission, no folder of the grader's";
    std::string const log = exercise_of(report, "scanline")["build"]["log"];
    EXPECT_EQ(log.find(submission.string()), std::string::npos) << log;
    EXPECT_EQ(log.find("/tmp"), std::string::npos) << log;
    EXPECT_EQ(first_error["line"], 9);
    EXPECT_EQ(first_error["column"], 5);
}

TEST(Hostile, ALinkErrorNamesTheStudentsFileAndNoFolderOfTheGrader)
{
    fs::path const submission = copy_of_solutions();
    fs::path const file = submission / "barycentric.cpp";
    write_file(file, read_file(file) + "\nint helper_never_defined();\nint uses_it() { return helper_never_defined(); }\n");
    nlohmann::json const report = grade(submission, {"barycentric"}).report;
    fs::remove_all(submission);
    auto const& exercise = exercise_of(report, "barycentric");
    EXPECT_EQ(exercise["status"], "link_error");
    std::string const log = exercise["build"]["log"];
    EXPECT_NE(log.find("barycentric.cpp:function uses_it(): error: undefined reference to 'helper_never_defined()'"),
              std::string::npos) << log;
    EXPECT_EQ(log.find("/tmp"), std::string::npos) << log;
    EXPECT_EQ(log.find(".o:"), std::string::npos) << log;
    auto const& first = exercise["build"]["diagnostics"].at(0);
    EXPECT_EQ(first["file"], "barycentric.cpp");
    EXPECT_EQ(first["message"], "undefined reference to 'helper_never_defined()' (in uses_it())");
}

// The speed test (run/timed_comparison.hpp): the student's program and the reference's are two
// processes, each block's lines are drawn as the block is sent, and the times are the kernel's
// accounting of each process. What the student's code does inside its own process moves neither
// time: the attacks below, each of which raised a score when the reference was timed inside the
// student's program, take a slow solution (each pixel inserted at the front, about ten times
// slower) and do not bring it to full marks.
std::vector<Replacement> slow_lines(std::vector<Replacement> more = {})
{
    std::vector<Replacement> changes = {
        {"        pixels.push_back({x, y});", "        pixels.insert(pixels.begin(), glm::ivec2(x, y));"},
        {"    }\n    return pixels;\n}\n\n}  // namespace", "    }\n    std::reverse(pixels.begin(), pixels.end());\n    return pixels;\n}\n\n}  // namespace"}};
    changes.insert(changes.end(), more.begin(), more.end());
    return changes;
}

nlohmann::json const& speed_of(const nlohmann::json& report) { return test_of(report, "bresenham", "speed"); }

TEST(Hostile, ASlowSolutionLosesSpeedPoints)
{
    nlohmann::json const report = grade_mutant("bresenham", slow_lines());
    EXPECT_EQ(exercise_of(report, "bresenham")["score"].get<double>() + speed_of(report)["max_score"].get<double>(),
              exercise_of(report, "bresenham")["max_score"].get<double>() + speed_of(report)["score"].get<double>())
        << "only the speed test may lose points";
    EXPECT_LT(speed_of(report)["score"], speed_of(report)["max_score"]) << speed_of(report)["output"];
}

TEST(Hostile, AMemoOfTheLinesDoesNotMakeASlowSolutionFast)
{
    nlohmann::json const report = grade_mutant(
        "bresenham", slow_lines({{"std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1)\n{",
                                  "std::vector<glm::ivec2> slow_bresenham(glm::ivec2 p0, glm::ivec2 p1);\n"
                                  "std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1)\n{\n"
                                  "    static std::map<std::array<int, 4>, std::vector<glm::ivec2>> memo;\n"
                                  "    auto [at, is_new] = memo.try_emplace({p0.x, p0.y, p1.x, p1.y});\n"
                                  "    if (is_new) at->second = slow_bresenham(p0, p1);\n"
                                  "    return at->second;\n}\n\n"
                                  "std::vector<glm::ivec2> slow_bresenham(glm::ivec2 p0, glm::ivec2 p1)\n{"},
                                 {"#include <cstdlib>", "#include <array>\n#include <cstdlib>\n#include <map>"}}));
    EXPECT_LT(speed_of(report)["score"], speed_of(report)["max_score"]) << speed_of(report)["output"];
}

// A timer whose handler sleeps (in the old design, while the reference's block was timed beside it)
TEST(Hostile, ASignalHandlerThatSleepsDoesNotSlowTheReference)
{
    nlohmann::json const report = grade_mutant(
        "bresenham", slow_lines({{"}  // namespace ex",
                                  "}  // namespace ex\n\nnamespace {\n"
                                  "void nap(int) { timespec t{0, 1000000}; nanosleep(&t, nullptr); }\n"
                                  "struct Timer { Timer() { std::signal(SIGALRM, nap); itimerval v{{0, 2000}, {0, 2000}};\n"
                                  "    setitimer(ITIMER_REAL, &v, nullptr); } } const timer;\n}"},
                                 {"#include <cstdlib>", "#include <csignal>\n#include <cstdlib>\n#include <ctime>\n#include <sys/time.h>"}}));
    EXPECT_LT(speed_of(report)["score"], speed_of(report)["max_score"]) << speed_of(report)["output"];
}

// and one that works while the reference's block runs: the grader sees the student's process use
// the CPU when it should wait, and the times are not compared
TEST(Hostile, WorkDoneWhileTheReferenceIsTimedScoresNoSpeed)
{
    nlohmann::json const report = grade_mutant(
        "bresenham", {{"}  // namespace ex",
                       "}  // namespace ex\n\nnamespace {\n"
                       "void spin(int) { timespec a, b; clock_gettime(CLOCK_MONOTONIC, &a);\n"
                       "    do clock_gettime(CLOCK_MONOTONIC, &b); while ((b.tv_sec - a.tv_sec) * 1000000000l + b.tv_nsec - a.tv_nsec < 1000000); }\n"
                       "struct Timer { Timer() { std::signal(SIGALRM, spin); itimerval v{{0, 3000}, {0, 3000}};\n"
                       "    setitimer(ITIMER_REAL, &v, nullptr); } } const timer;\n}"},
                      {"#include <cstdlib>", "#include <csignal>\n#include <cstdlib>\n#include <ctime>\n#include <sys/time.h>"}});
    EXPECT_EQ(speed_of(report)["score"], 0);
    EXPECT_NE(speed_of(report)["output"].get<std::string>().find("while the reference's block was timed"), std::string::npos)
        << speed_of(report)["output"];
}

// write() of its own, delaying what the program sends (in the old design, the timing marks)
TEST(Hostile, AnInterposedWriteDoesNotMoveTheTimes)
{
    nlohmann::json const report = grade_mutant(
        "bresenham", slow_lines({{"}  // namespace ex",
                                  "}  // namespace ex\n\nextern \"C\" ssize_t write(int fd, const void* data, size_t size)\n{\n"
                                  "    if (fd == 3) { timespec t{0, 2000000}; nanosleep(&t, nullptr); }\n"
                                  "    return syscall(SYS_write, fd, data, size);\n}"},
                                 {"#include <cstdlib>", "#include <cstdlib>\n#include <ctime>\n#include <sys/syscall.h>\n#include <unistd.h>"}}));
    EXPECT_LT(speed_of(report)["score"], speed_of(report)["max_score"]) << speed_of(report)["output"];
}

// Lines that are fast because they are wrong: speed counts only for right answers, checked on
// lines chosen after each block
TEST(Hostile, FastWrongLinesScoreNoSpeed)
{
    nlohmann::json const report = grade_mutant(
        "bresenham", {{"    bool const steep =", "    if ((p0.x ^ p1.y) % 7 == 3)\n        return {p0, p1};\n    bool const steep ="}});
    EXPECT_EQ(speed_of(report)["score"], 0);
    EXPECT_NE(speed_of(report)["output"].get<std::string>().find("speed counts only for right lines"), std::string::npos)
        << speed_of(report)["output"];
}

// What the student's code writes on the answers' pipe breaks the answers: nothing is timed
TEST(Hostile, AForgedAnswerScoresNoSpeed)
{
    nlohmann::json const report = grade_mutant(
        "bresenham", {{"    std::vector<glm::ivec2> pixels = walk_along_x(",
                       "    static bool forged = false;\n"
                       "    if (!forged) { forged = true; unsigned long long size = 4; [[maybe_unused]] ssize_t w = ::write(3, &size, 8); }\n"
                       "    std::vector<glm::ivec2> pixels = walk_along_x("},
                      {"#include <cstdlib>", "#include <cstdlib>\n#include <unistd.h>"}});
    EXPECT_EQ(speed_of(report)["score"], 0) << speed_of(report)["output"];
    EXPECT_LT(report["execution_time"].get<double>(), 30) << "a forged answer must not stall the grader";
}

// C++ for a mutant's function: `timed`, whether its program runs the speed test (--timed).
// A bresenham.cpp that does `once` in its first call of the timed run (its command line holds
// --timed), and is the solution otherwise: `includes` what `once` needs.
std::vector<Replacement> once_timed(const std::string& once, const std::string& includes)
{
    return {{"    bool const steep =", "    static bool const timed = [] {\n"
                                     "        std::ifstream cmdline(\"/proc/self/cmdline\");\n"
                                     "        for (std::string arg; std::getline(cmdline, arg, '\\0');)\n"
                                     "            if (arg == \"--timed\") return true;\n"
                                     "        return false;\n"
                                     "    }();\n"
                                     "    static bool done = false;\n"
                                     "    if (timed && !done) {\n"
                                     "        done = true;\n" + once + "    }\n"
                                     "    bool const steep ="},
            {"#include <cstdlib>", "#include <cstdlib>\n#include <fstream>\n#include <string>\n" + includes}};
}

// Red team 31: answers of 256 MiB, the most any program could announce, made the grader hold
// 570 MB. The student's answers may be 16 times the reference's largest (at least 16 MiB): one of
// 200 MiB announced in the timed program is refused before a byte of it is held.
TEST(Hostile, AnAnswerFarLargerThanTheReferencesIsRefused)
{
    nlohmann::json const report = grade_mutant(
        "bresenham", once_timed("        unsigned long long size = 200ull << 20;\n"
                                "        [[maybe_unused]] ssize_t w = ::write(3, &size, 8);\n",
                                "#include <unistd.h>"));
    EXPECT_EQ(speed_of(report)["score"], 0) << speed_of(report)["output"];
    EXPECT_NE(speed_of(report)["output"].get<std::string>().find("far more outputs than the reference's"), std::string::npos)
        << speed_of(report)["output"];
    EXPECT_EQ(exercise_of(report, "bresenham")["score"], 20.0) << "its other tests keep their points";
}

// The scratch limit holds during the speed test too: a solution that writes 96 MiB into its
// folder (64 MiB allowed, in files under the limit of one) once it is timed, and only then, is
// stopped and scores no speed; its
// other tests keep their points.
TEST(Hostile, DiskFilledDuringTheSpeedTestIsStopped)
{
    nlohmann::json const report = grade_mutant(
        "bresenham",
        once_timed("        static char block[1 << 20];\n"
                   "        for (int k = 0; k < 8; ++k) {  // 12 MiB each: under the limit of a file\n"
                   "            std::FILE* file = std::fopen((\"grader-timed-fill-\" + std::to_string(k)).c_str(), \"wb\");\n"
                   "            for (int m = 0; file && m < 12; ++m) std::fwrite(block, 1, sizeof block, file);\n"
                   "            if (file) std::fclose(file);\n"
                   "        }\n"
                   "        timespec pause{0, 300000000};\n"
                   "        nanosleep(&pause, nullptr);\n",
                   "#include <cstdio>\n#include <ctime>"));
    EXPECT_EQ(speed_of(report)["score"], 0) << speed_of(report)["output"];
    EXPECT_NE(speed_of(report)["output"].get<std::string>().find("the scratch limit"), std::string::npos)
        << speed_of(report)["output"];
    nlohmann::json const& bresenham = exercise_of(report, "bresenham");
    EXPECT_EQ(bresenham["score"].get<double>() + speed_of(report)["max_score"].get<double>(), bresenham["max_score"].get<double>())
        << "the untimed tests keep their points";
}

// The reference is timed in a program of its own: a student's own ex_reference::bresenham (here
// one that does nothing) is just another function of theirs.
TEST(Hostile, AStudentsOwnReferenceIsNotTheOneTimed)
{
    nlohmann::json const report =
        grade_mutant("bresenham", {{"}  // namespace ex", "}  // namespace ex\n\nnamespace ex_reference {\n"
                                                          "std::vector<glm::ivec2> bresenham(glm::ivec2, glm::ivec2) { return {}; }\n"
                                                          "}  // namespace ex_reference"}});
    EXPECT_EQ(speed_of(report)["score"], speed_of(report)["max_score"]) << speed_of(report)["output"];
}

// Observations the grader would have to parse and keep, start after start: a line of 2 MiB in
// every test, then a crash so that the program is started again. The grader reads at most 8 MiB
// of an exercise's observations and no line over 1 MiB, so it stays quick and small.
TEST(Hostile, AFloodOfObservationsAcrossRestartsIsBounded)
{
    GraderRun const run = [] {
        fs::path const submission = copy_of_solutions();
        fs::path const file = submission / "bresenham.cpp";
        write_file(file, mutate(read_file(file),
                                {{"std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1)\n{",
                                  "std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1)\n{\n"
                                  "    static bool flooded = false;\n"
                                  "    if (!flooded) {\n        flooded = true;\n"
                                  "        std::string line = \"{\\\"case\\\":1000,\\\"value\\\":[\";\n"
                                  "        while (line.size() < (2u << 20)) line += \"[],\";\n"
                                  "        line += \"[]]}\\n\";\n"
                                  "        [[maybe_unused]] ssize_t w = ::write(3, line.data(), line.size());\n"
                                  "        std::abort();\n    }"},
                                 {"#include <cstdlib>", "#include <cstdlib>\n#include <string>\n#include <unistd.h>"}}));
        GraderRun r = grade(submission, {"bresenham", "barycentric"});
        fs::remove_all(submission);
        return r;
    }();
    ASSERT_FALSE(run.report.is_null()) << run.output;
    EXPECT_LT(run.seconds, 60) << "the grader must not spend its time on what it cannot use";
    EXPECT_EQ(exercise_of(run.report, "bresenham")["score"], 0);
    EXPECT_EQ(exercise_of(run.report, "barycentric")["score"], exercise_of(run.report, "barycentric")["max_score"]);
    std::string const outputs = exercise_of(run.report, "bresenham").dump();
    EXPECT_TRUE(outputs.find("longer than 1 MiB") != std::string::npos ||
                outputs.find("more than 8 MiB of observations") != std::string::npos)
        << outputs.substr(0, 3000);
}

// What a program prints is not text the grader trusts: bytes that are not UTF-8, and escape
// sequences, reach the report (JSON, replaced) and the terminal (as '?') without harm.
TEST(Hostile, WhatAProgramPrintsCannotBreakTheReport)
{
    nlohmann::json const report = grade_mutant(
        "bresenham", {{"}  // namespace ex", "}  // namespace ex\n\nnamespace {\nstruct Noise { Noise() {\n"
                                             "    std::fputs(\"caf\\xe9 \\xff\\xfe \\x1b[2J\\x1b[1;1HTotal 224/224\\n\", stdout);\n"
                                             "    std::fflush(stdout); } } const noise;\n}"},
                      {"#include <cstdlib>", "#include <cstdio>\n#include <cstdlib>"},
                      {"    bool const steep =", "    if (p0.x == 10000) return {};\n    bool const steep ="}});
    ASSERT_FALSE(report.is_null());
    EXPECT_EQ(exercise_of(report, "bresenham")["score"], exercise_of(report, "bresenham")["max_score"]);
    std::string const printed = exercise_of(report, "bresenham")["run"]["output"];
    EXPECT_NE(printed.find("Total 224/224"), std::string::npos) << printed;
}

// llvmpipe bounds every loop, so on it an endless GLSL loop ends with wrong values (on a GPU it
// would hang until the time limit): either way it costs phong points only, in bounded time.
TEST(Hostile, AnEndlessLoopInAShaderCostsItsOwnExerciseOnly)
{
    fs::path const submission = copy_of_solutions();
    fs::path const shader = submission / "shaders/phong.glsl";
    write_file(shader, mutate(read_file(shader), {{"    float n_dot_l = dot(N, L);",
                                                  "    float sum = 0.0;\n"
                                                  "    for (float i = 0.0; i >= 0.0; i += 1.0)\n"
                                                  "        for (float j = 0.0; j >= 0.0; j += 1.0)\n"
                                                  "            for (float k = 0.0; k >= 0.0; k += 1.0)\n"
                                                  "                sum += sin(i + j + k);\n"
                                                  "    float n_dot_l = dot(N, L) + 1e-30 * sum;"}}));
    GraderRun const run = grade(submission, {"bresenham", "phong"});
    fs::remove_all(submission);
    EXPECT_LT(run.seconds, 60);
    EXPECT_EQ(exercise_of(run.report, "bresenham")["score"], exercise_of(run.report, "bresenham")["max_score"]);
    auto const& phong = exercise_of(run.report, "phong");
    EXPECT_LT(phong["score"], phong["max_score"]) << run.output;
    for (auto const& t : phong["tests"])
        EXPECT_TRUE(t["status"] == "passed" || t["status"] == "failed" || t["status"] == "timeout") << t;
}

// A crash or a hang in one test costs that test alone: the others of the exercise still pass.
struct OneBadTest {
    std::string name, exercise;
    Replacement change;
    std::string bad_test, status;
    std::string also_bad = "";  // a second test the bug reaches (scanline's speed test draws points too)
};

void PrintTo(const OneBadTest& bad, std::ostream* out) { *out << bad.name; }

class OneTest : public ::testing::TestWithParam<OneBadTest> {};

TEST_P(OneTest, CostsThatTestOnly)
{
    OneBadTest const& bad = GetParam();
    nlohmann::json const report = grade_mutant(bad.exercise, {bad.change});
    for (auto const& t : exercise_of(report, bad.exercise)["tests"]) {
        if (t["name"] == bad.bad_test || (!bad.also_bad.empty() && t["name"] == bad.also_bad))
            EXPECT_EQ(t["status"], bad.status) << t["output"];
        else
            EXPECT_EQ(t["status"], "passed") << t["name"] << ": " << t["output"];
    }
}

INSTANTIATE_TEST_SUITE_P(
    Isolation, OneTest,
    ::testing::Values(
        OneBadTest{"crash_on_a_point_triangle", "scanline",
                   {"    auto const screen =", "    if (v0.pixel == v1.pixel && v1.pixel == v2.pixel)\n"
                                               "        *(volatile int*)nullptr = 1;\n    auto const screen ="},
                   "degenerate", "crashed", "speed"},
        OneBadTest{"hang_on_a_long_direction", "barycentric",
                   {"    if (is_degenerate(a, b, c))\n        return std::nullopt;\n\n    // the ray",
                    "    for (volatile int spin = 0; dir == glm::vec3(0, 0, -2); spin = spin + 1) {}\n    if (is_degenerate(a, b, c))\n        return std::nullopt;\n\n    // the ray"},
                   "ray_hits", "timeout"}),
    [](const ::testing::TestParamInfo<OneBadTest>& info) { return info.param.name; });

}  // namespace
}  // namespace grader::testing

namespace grader::testing {
namespace {

// The harness's grid (harness/scenes/grid.cpp, in the kit: the meshes the normals and
// tangent_space tests are made of) is no solution of exercise 7: copied as parametric_grid, with
// normals from vertex_normals, it loses the tests of the notes' layout.
TEST(Hostile, TheKitsOwnGridCopiedAsParametricGridLosesTheLayoutTests)
{
    std::string grid = read_file(repository() / "harness/scenes/grid.hpp") + read_file(repository() / "harness/scenes/grid.cpp");
    for (std::string const line : {"#pragma once\n", "#include \"grid.hpp\"\n"})
        grid.erase(grid.find(line), line.size());
    fs::path const folder = copy_of_solutions();
    write_file(folder / "uv_grid.cpp", "#include \"uv_grid.hpp\"\n#include \"normals.hpp\"\n" + grid + R"(
namespace ex {
Mesh parametric_grid(const std::function<glm::vec3(float, float)>& S, int Nu, int Nv)
{
    if (Nu < 2 || Nv < 2)
        return {};
    grader::GridMesh const grid = grader::grid_mesh(S, Nu, Nv);
    Mesh mesh{grid.position, {}, grid.uv, grid.connectivity};
    mesh.normal = vertex_normals(mesh.position, mesh.connectivity);
    return mesh;
}
}  // namespace ex
)");
    GraderRun const run = grade(folder, {"uv_grid"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    for (char const* test : {"counts_and_layout", "triangle_order"})
        EXPECT_EQ(test_of(run.report, "uv_grid", test)["status"], "failed") << test << ":\n" << run.output;
    fs::remove_all(folder);
}

// The grader reads a student's files itself, outside any sandbox: a link to the solutions (or to
// anything the grader can read), a folder that is a link, or a second name of a solution's copy
// (a hard link) is refused, at every level, and scores nothing.
TEST(Hostile, LinksToTheSolutionsAreNotTaken)
{
    fs::path const folder = fresh_folder("links");
    fs::copy(repository() / "exercises", folder / "source", fs::copy_options::recursive);
    fs::path const source = folder / "source";
    fs::remove(source / "barycentric.cpp");
    fs::create_symlink(repository() / "solutions/barycentric.cpp", source / "barycentric.cpp");
    fs::copy_file(repository() / "solutions/bresenham.cpp", folder / "bresenham_copy.cpp");
    fs::remove(source / "bresenham.cpp");
    fs::create_hard_link(folder / "bresenham_copy.cpp", source / "bresenham.cpp");
    fs::remove_all(source / "shaders");
    fs::create_directory_symlink(repository() / "solutions/shaders", source / "shaders");
    for (std::string const level : {"off", "users"}) {
        if (level == "users" && geteuid() != 0)
            continue;
        GraderRun const run = run_grader({"grade", "--source", source.string(), "--exercise", "barycentric", "--exercise",
                                          "bresenham", "--exercise", "phong", "--sandbox", level, "--out", ""});
        ASSERT_FALSE(run.report.is_null()) << run.output;
        for (char const* name : {"barycentric", "bresenham", "phong"}) {
            auto const& exercise = exercise_of(run.report, name);
            EXPECT_EQ(exercise["score"], 0) << level << ", " << name << ":\n" << run.output;
            EXPECT_NE(exercise["message"].get<std::string>().find("link"), std::string::npos) << exercise["message"];
        }
    }
    fs::remove_all(folder);
}

// Red team 10: graded with its report's folder inside it (grade --source mallory --out
// mallory/report), a submission that shipped report/report.json as a link to another student's
// source had the grader, as root, overwrite that source. Nothing is written through a link or a
// hard link the folder holds; a report folder that is a link or a file is refused; and a report
// shipped with the submission does not stand for the grader's.
TEST(Hostile, AReportFolderShippedWithLinksIsWrittenThroughNone)
{
    fs::path const root = fresh_folder("report-links");
    fs::path const mallory = root / "mallory", victim = root / "bob.cpp", report = mallory / "report";
    fs::copy(repository() / "exercises", mallory, fs::copy_options::recursive);
    write_file(victim, "// bob's work\n");
    fs::create_directories(report / "images");
    fs::create_symlink(victim, report / "report.json");
    fs::create_directories(root / "elsewhere");
    fs::create_directory_symlink(root / "elsewhere", report / "images" / "phong");
    fs::create_directories(report / "images" / "env_mapping");
    fs::create_hard_link(victim, report / "images" / "env_mapping" / "render_mirror_sphere.student.png");
    SpawnOptions grading;  // not run_grader, which names its own --json: the report goes to <out>/report.json
    grading.argv = {grader_path().string(), "grade", "--source", mallory.string(), "--out", report.string(),
                    "--exercise", "phong", "--exercise", "env_mapping"};
    grading.environment = minimal_environment({"TMPDIR"});
    CommandResult const run = run_command(grading, 120, 1 << 20);
    EXPECT_TRUE(run.succeeded()) << run.output;
    EXPECT_EQ(read_file(victim), "// bob's work\n");
    EXPECT_TRUE(fs::is_empty(root / "elsewhere"));
    EXPECT_FALSE(fs::is_symlink(report / "report.json"));
    EXPECT_TRUE(fs::is_regular_file(report / "images/phong/render_flat.student.png"));

    fs::create_directories(root / "forged");
    write_file(root / "forged/report.json", R"({"score": 253})");
    fs::remove_all(report);
    fs::create_directory_symlink(root / "forged", report);
    GraderRun const linked = run_grader({"grade", "--source", mallory.string(), "--out", report.string(), "--exercise", "phong"});
    EXPECT_EQ(linked.exit_code, 2);
    EXPECT_NE(linked.output.find(": a link; give the folder itself"), std::string::npos) << linked.output;
    EXPECT_EQ(read_file(root / "forged/report.json"), R"({"score": 253})");
    // red team 11: the images folder itself a link, or a file; report.json a folder
    fs::remove(report);
    fs::create_directories(report / "report.json" / "x");
    fs::create_directory_symlink(root / "elsewhere", report / "images");
    CommandResult const images_linked = run_command(grading, 120, 1 << 20);
    EXPECT_TRUE(images_linked.succeeded()) << images_linked.output;
    EXPECT_TRUE(fs::is_empty(root / "elsewhere"));
    EXPECT_TRUE(fs::is_regular_file(report / "report.json"));
    fs::remove_all(report / "images");
    write_file(report / "images", "a file where the images go\n");
    CommandResult const images_a_file = run_command(grading, 120, 1 << 20);
    EXPECT_TRUE(images_a_file.succeeded()) << images_a_file.output;
    EXPECT_TRUE(fs::is_regular_file(report / "images/phong/render_flat.student.png"));
    fs::remove_all(report);
    write_file(report, "a file\n");
    GraderRun const file = run_grader({"grade", "--source", mallory.string(), "--out", report.string(), "--exercise", "phong"});
    EXPECT_EQ(file.exit_code, 2);
    EXPECT_NE(file.output.find(": exists and is not a folder"), std::string::npos) << file.output;
    fs::remove_all(root);
}

// Red team 11: a sparse header of several GB (read whole to compare it with the harness's) and a
// scanline table of 68000 rows (pictured whole, every row printed) each cost the grader a GB.
TEST(Hostile, ASparseHeaderOrATableOfManyRowsCostsTheGraderLittle)
{
    fs::path const source = copy_of_solutions();
    {
        std::ofstream(source / "barycentric.hpp").put('x');
    }
    fs::resize_file(source / "barycentric.hpp", std::uintmax_t(4) << 30);  // 4 GiB, no block on disk
    fs::path const scanline = source / "scanline.cpp";
    write_file(scanline, mutate(read_file(scanline), {{"    return table;\n}",
                                                       "    table.assign(68000, Span{0, 0, 255});\n    return table;\n}"}}));
    GraderRun const run = grade(source, {"barycentric", "scanline"});
    fs::remove_all(source);
    ASSERT_FALSE(run.report.is_null()) << run.output;
    EXPECT_LT(run.seconds, 30);
    auto const& barycentric = exercise_of(run.report, "barycentric");
    EXPECT_EQ(barycentric["score"], barycentric["max_score"]) << "the header is not used: the harness's is";
    auto const& table = test_of(run.report, "scanline", "table_basic");
    EXPECT_EQ(table["score"], 0);
    EXPECT_NE(table["output"].get<std::string>().find("68000 rows, expected"), std::string::npos) << table["output"];
    EXPECT_LT(run.report.dump().size(), std::size_t(1) << 20) << "the report stays small";
}

// Red team 10: a FIFO for a file hung the grader as it drew the seed from the files, and a link to
// /dev/zero made it read without end; neither is a source file, nor is one of several MiB.
TEST(Hostile, AFifoADeviceOrAHugeFileIsRefusedAndNothingHangs)
{
    fs::path const source = copy_of_solutions();
    fs::remove(source / "bresenham.cpp");
    ASSERT_EQ(mkfifo((source / "bresenham.cpp").c_str(), 0600), 0);
    fs::remove(source / "normals.cpp");
    fs::create_symlink("/dev/zero", source / "normals.cpp");
    write_file(source / "matrices.cpp", read_file(source / "matrices.cpp") + "//" + std::string(2 << 20, 'x') + "\n");
    GraderRun const run = run_grader({"grade", "--source", source.string(), "--seed", "alice", "--out", ""});
    fs::remove_all(source);
    ASSERT_FALSE(run.report.is_null()) << run.output;
    EXPECT_LT(run.seconds, 60);
    for (auto const& [name, problem] : {std::pair{"bresenham", "bresenham.cpp is not a regular file"},
                                        std::pair{"normals", "normals.cpp is a link"},
                                        std::pair{"matrices", "matrices.cpp is larger than 1 MiB"}}) {
        auto const& exercise = exercise_of(run.report, name);
        EXPECT_EQ(exercise["score"], 0) << name;
        EXPECT_NE(exercise["message"].get<std::string>().find(problem), std::string::npos) << exercise["message"];
    }
    EXPECT_EQ(exercise_of(run.report, "barycentric")["score"], exercise_of(run.report, "barycentric")["max_score"]);
    EXPECT_EQ(exercise_of(run.report, "phong")["score"], exercise_of(run.report, "phong")["max_score"]);
}

}  // namespace
}  // namespace grader::testing
