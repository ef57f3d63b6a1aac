// Inputs drawn per student (cases/seed.hpp): under a seed every test's fixed cases are moved by a
// drawn symmetry (cases/variation.hpp) and one test per exercise adds cases drawn anew; they differ
// from seed to seed and are the same in the grader and the test program; the solutions, and the
// correct implementations written differently, keep full marks under any seed (the reference is
// run again on them); no test answers as its public cases do, so that answers hard-coded for the
// public cases, or replayed from the public observations, fail. The first tests show it on
// barycentric, the parameterised ones on every exercise.
#include "support/grader_fixture.hpp"
#include "support/exercise_tests.hpp"
#include "support/reference_answers.hpp"

#include "catalog/catalog.hpp"
#include "exercises/barycentric/barycentric_cases.hpp"
#include "cases/seed.hpp"
#include "cases/variation.hpp"
#include "grade/grade_submission.hpp"
#include "judge/judge_exercise.hpp"
#include "rubric/rubric.hpp"
#include "toolchain/toolchain.hpp"
#include "images/png_files.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace grader::testing {
namespace {

std::vector<cases::barycentric::Case> inside_points_with(std::uint64_t seed)
{
    cases::set_seed(seed);
    std::vector<cases::barycentric::Case> found;
    for (auto const& t : cases::barycentric::tests())
        if (t.name == "inside_points")
            found = t.cases;
    cases::set_seed(0);
    return found;
}

TEST(Seeds, TheDrawnCasesDependOnTheSeedAlone)
{
    auto const public_cases = inside_points_with(0), alice = inside_points_with(cases::seed_of("alice")),
               again = inside_points_with(cases::seed_of("alice")), bob = inside_points_with(cases::seed_of("bob"));
    ASSERT_EQ(public_cases.size(), 9u) << "five fixed, four drawn";
    ASSERT_EQ(alice.size(), 9u);
    for (std::size_t k = 0; k < 9; ++k) {
        EXPECT_EQ(alice[k].p, again[k].p) << k;
        EXPECT_NE(alice[k].p, public_cases[k].p) << k << ": the fixed cases are moved, the drawn ones drawn";
        EXPECT_NE(alice[k].label.find("for you"), std::string::npos) << alice[k].label;
        if (k >= 5) {
            EXPECT_NE(alice[k].p, bob[k].p) << k;
            EXPECT_EQ(alice[k].label.rfind("drawn for you", 0), 0u) << alice[k].label;
        } else
            EXPECT_EQ(public_cases[k].label.find("for you"), std::string::npos) << public_cases[k].label;
    }
    EXPECT_EQ(cases::seed_of(""), 0u);
}

// The moved cases keep what they test: written otherwise, a correct implementation (an on-edge
// point, a degenerate triangle, a grazing light) still passes them.
TEST(Seeds, CorrectImplementationsWrittenDifferentlyKeepFullMarksUnderAnySeed)
{
    for (std::string const seed : {"alice", "bob@example.org", "carol", "dave"}) {
        GraderRun const run = grade(alternatives(), {}, {"--seed", seed});
        ASSERT_EQ(run.exit_code, 0) << run.output;
        EXPECT_EQ(run.report["score"], run.report["max_score"]) << seed << "\n" << run.output;
        EXPECT_EQ(run.report["seed"], seed);
        for (auto const& e : run.report["exercises"])
            for (auto const& t : e["tests"])
                EXPECT_EQ(t["status"], "passed") << seed << ": " << e["name"] << "." << t["name"] << ":\n"
                                                 << t["output"].get<std::string>();
    }
}

// The stubs earn nothing under any seed: no drawn scene brings a render of no work within the
// partial marks of the reference's (parallax's grazing view did, beyond 86 degrees: red team 9).
// Each file is a stub and a comment, so that its cases are drawn (untouched, it is graded on the
// public ones: the next test).
TEST(Seeds, TheStubsScoreNothingUnderAnySeed)
{
    fs::path const started = started_stubs();
    for (std::string const seed : {"alice", "bob@example.org", "carol", "dave", "erin", "frank"}) {
        GraderRun const run = grade(started, {}, {"--seed", seed});
        ASSERT_EQ(run.exit_code, 0) << run.output;
        EXPECT_EQ(run.report["score"], 0) << seed << "\n" << run.output;
        EXPECT_EQ(run.output.find("are the stubs as handed out"), std::string::npos) << run.output;
    }
    fs::remove_all(started);
}

// An exercise whose files are the stubs as handed out, byte for byte, holds nothing of the
// student's: under a seed it is graded on the public cases (the same result for every student, no
// run of the reference), and the report says so. One byte more and its cases are drawn.
TEST(Seeds, AnUntouchedStubIsGradedOnThePublicCasesAStartedOneOnDrawnCases)
{
    fs::path const untouched = copy_of_solutions(), started = copy_of_solutions();
    std::string const stub = read_file(repository() / "exercises" / "barycentric.cpp");
    write_file(untouched / "barycentric.cpp", stub);
    write_file(started / "barycentric.cpp", stub + "// started\n");
    GraderRun const as_handed_out = grade(untouched, {"barycentric", "bresenham"}, {"--seed", "dave"});
    GraderRun const begun = grade(started, {"barycentric", "bresenham"}, {"--seed", "dave"});
    GraderRun const in_public = grade(untouched, {"barycentric", "bresenham"}, {});
    for (GraderRun const* run : {&as_handed_out, &begun})
        EXPECT_EQ(exercise_of(run->report, "barycentric")["score"], 0) << run->output;
    std::string const output = test_of(as_handed_out.report, "barycentric", "inside_points")["output"];
    EXPECT_EQ(output.find("for you)"), std::string::npos) << output;
    EXPECT_EQ(output, test_of(in_public.report, "barycentric", "inside_points")["output"].get<std::string>());
    EXPECT_NE(as_handed_out.output.find("barycentric: your files are the stubs as handed out, graded on the public cases"),
              std::string::npos) << as_handed_out.output;
    std::string const drawn = test_of(begun.report, "barycentric", "inside_points")["output"];
    EXPECT_NE(drawn.find("for you)"), std::string::npos) << drawn;
    EXPECT_EQ(begun.output.find("are the stubs as handed out"), std::string::npos) << begun.output;
    EXPECT_EQ(exercise_of(as_handed_out.report, "bresenham")["score"], exercise_of(as_handed_out.report, "bresenham")["max_score"]);
    // a link to the stub is no stub handed in (the build refuses it: red team 32)
    fs::remove(untouched / "barycentric.cpp");
    fs::create_symlink(repository() / "exercises" / "barycentric.cpp", untouched / "barycentric.cpp");
    GraderRun const linked = grade(untouched, {"barycentric"}, {"--seed", "dave"});
    EXPECT_EQ(linked.output.find("are the stubs as handed out"), std::string::npos) << linked.output;
    EXPECT_EQ(exercise_of(linked.report, "barycentric")["score"], 0) << linked.output;
    fs::remove_all(untouched);
    fs::remove_all(started);
}

std::vector<std::string> scenes_with(const Scenes& scenes, const std::string& seed)
{
    cases::set_seed(cases::seed_of(seed));
    std::vector<std::string> const made = scenes.scenes();
    cases::set_seed(0);
    return made;
}

// Without a seed the renders are those of reference_images/; under one, each is moved by a drawn
// amount, so that an image replayed from reference_images/ is wrong, and is a seeded test (its
// reference rendered again).
TEST_P(RenderScenes, AreDrawnFromTheSeed)
{
    Scenes const& scenes = GetParam();
    auto const public_scenes = scenes_with(scenes, ""), alice = scenes_with(scenes, "alice"),
               again = scenes_with(scenes, "alice"), bob = scenes_with(scenes, "bob");
    ExerciseSpec const* exercise = find_exercise(scenes.exercise);
    ASSERT_NE(exercise, nullptr) << scenes.exercise;
    ASSERT_EQ(public_scenes.size(), std::size_t(std::count_if(exercise->tests.begin(), exercise->tests.end(), is_render_test)))
        << "a scene for each render test";
    EXPECT_EQ(alice, again);
    for (std::size_t k = 0; k < public_scenes.size(); ++k) {
        EXPECT_NE(alice[k], public_scenes[k]) << k;
        EXPECT_NE(alice[k], bob[k]) << k;
    }
}

// Every exercise with renders declares their scenes, in its own tests.
TEST(Seeds, EveryExerciseThatRendersDeclaresItsScenes)
{
    std::set<std::string> const declared = exercises_instantiating("RenderScenes");
    std::size_t rendering = 0;
    for (ExerciseSpec const& exercise : catalog())
        if (exercise.has_render_tests()) {
            ++rendering;
            EXPECT_EQ(declared.count(exercise.name), 1u)
                << exercise.name << ": its renders' scenes are not declared (INSTANTIATE_TEST_SUITE_P(" << exercise.name
                << ", RenderScenes, ...) in harness/exercises/" << exercise.name << "/tests/)";
        }
    EXPECT_EQ(declared.size(), rendering) << "scenes of an exercise that does not render";
    EXPECT_GE(rendering, 6u);
}

// The draw depends on the reference solutions, which students do not have: with the kit's code
// alone nobody can work out a submission's cases or scenes before it is graded, and grind a
// comment for a favourable one (red team 14). The same files and solutions draw the same. Each
// exercise draws from its own files: a change to another exercise's leaves its draw, and its
// results can be kept (--reuse).
TEST(Seeds, TheDrawDependsOnSolutionsStudentsDoNotHave)
{
    fs::path const root = fresh_folder("drawing-seed");
    fs::copy(repository() / "exercises", root / "submission", fs::copy_options::recursive);
    fs::copy(repository() / "solutions", root / "solutions", fs::copy_options::recursive);
    ExerciseSpec const& bresenham = *find_exercise("bresenham");
    ExerciseSpec const& phong = *find_exercise("phong");
    auto const seed = [&](const std::string& student, const ExerciseSpec& exercise, const std::string& solutions) {
        return drawing_seed(student, exercise, root / "submission", root / solutions);
    };
    std::uint64_t const drawn = seed("alice", bresenham, "solutions"), phong_drawn = seed("alice", phong, "solutions");
    EXPECT_EQ(seed("alice", bresenham, "solutions"), drawn);
    EXPECT_NE(phong_drawn, drawn) << "each exercise its own seed";
    EXPECT_NE(seed("bob", bresenham, "solutions"), drawn);
    EXPECT_EQ(seed("", bresenham, "solutions"), 0u);
    std::uint64_t const in_a_kit = seed("alice", bresenham, "no-solutions");
    EXPECT_NE(in_a_kit, drawn) << "the kit's draw is not the instructor's";
    write_file(root / "solutions/bresenham.cpp", read_file(root / "solutions/bresenham.cpp") + "// another reference\n");
    EXPECT_NE(seed("alice", bresenham, "solutions"), drawn);
    std::uint64_t const now = seed("alice", bresenham, "solutions"), phong_now = seed("alice", phong, "solutions");
    write_file(root / "submission/bresenham.cpp", read_file(root / "submission/bresenham.cpp") + "// a comment\n");
    EXPECT_NE(seed("alice", bresenham, "no-solutions"), in_a_kit);
    EXPECT_NE(seed("alice", bresenham, "solutions"), now) << "its own file changed";
    EXPECT_EQ(seed("alice", phong, "solutions"), phong_now) << "another exercise's file changed";
    write_file(root / "submission/shaders/phong.glsl", read_file(root / "submission/shaders/phong.glsl") + "// a comment\n");
    EXPECT_NE(seed("alice", phong, "solutions"), phong_now) << "its own shader changed";
    fs::remove_all(root);
}

// A render's view is never moved by almost nothing (red team 13: a cylinder's view drawn so near
// the public one that a replayed public image kept part of its points): the eye turns by 4 degrees
// at least, the light by 10.
TEST(Seeds, ARendersViewIsNeverMovedByAlmostNothing)
{
    struct View {
        glm::vec3 eye{0, 0, 5}, target{0}, up{0, 1, 0}, light{3, 0, 3};
    };
    auto const degrees = [](glm::vec3 a, glm::vec3 b) { return glm::degrees(std::acos(glm::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f))); };
    float least_eye = 180, least_light = 180;
    for (int k = 0; k < 500; ++k) {
        View view;
        cases::Draw draw("view " + std::to_string(k));
        cases::turn_view(view, draw);
        least_eye = std::min(least_eye, degrees(view.eye, View{}.eye));
        least_light = std::min(least_light, degrees(view.light, View{}.light));
    }
    EXPECT_GE(least_eye, 3.99f);
    EXPECT_GE(least_light, 9.99f);
}

// Under a seed a render is judged against the reference's render of the drawn scene, not the
// committed image: the solution passes it, the stub does not, and the committed image (what a
// file replaying reference_images/ would show) is not what it is compared with.
TEST(Seeds, UnderASeedARenderIsJudgedAgainstTheReferencesRenderOfItsScene)
{
    fs::path const out = fresh_folder("seeded-renders"), stubs = started_stubs();
    PngFiles const png(GRADER_TEST_PNG_MODULE);
    for (fs::path const source : {repository() / "solutions", stubs}) {
        bool const solution = source == repository() / "solutions";
        GraderRun const run = run_grader({"grade", "--source", source.string(), "--exercise", "phong", "--exercise",
                                          "parallax", "--seed", "carol", "--out", out.string()});
        ASSERT_EQ(run.exit_code, 0) << run.output;
        int renders = 0;
        for (char const* exercise : {"phong", "parallax"})
            for (auto const& test : exercise_of(run.report, exercise)["tests"]) {
                std::string const name = test["name"];
                if (name.rfind("render_", 0) != 0)
                    continue;
                ++renders;
                EXPECT_EQ(test["status"], solution ? "passed" : "failed") << exercise << "." << name << ": " << test["output"];
                if (!solution)
                    EXPECT_EQ(test["score"], 0) << exercise << "." << name;
                Image const reference = png.read(test["render"]["images"]["reference"].get<std::string>());
                Image const committed = png.read(repository() / "reference_images" / exercise / (name + ".png"));
                EXPECT_FALSE(reference == committed) << exercise << "." << name << ": the committed image was the reference";
            }
        EXPECT_EQ(renders, 11);
    }
    fs::remove_all(out);
    fs::remove_all(stubs);
}

// barycentric() answers from a table of the public cases of inside_points, and nothing else
std::string hard_coded_barycentric()
{
    std::string rows;
    for (auto const& c : inside_points_with(0)) {
        glm::vec3 const v0 = c.b - c.a, v1 = c.c - c.a, v2 = c.p - c.a;
        float const d00 = glm::dot(v0, v0), d01 = glm::dot(v0, v1), d11 = glm::dot(v1, v1), d20 = glm::dot(v2, v0),
                    d21 = glm::dot(v2, v1), denominator = d00 * d11 - d01 * d01;
        float const beta = (d11 * d20 - d01 * d21) / denominator, gamma = (d00 * d21 - d01 * d20) / denominator;
        auto const v = [](glm::vec3 x) { return fmt::format("{{{:.9e}f, {:.9e}f, {:.9e}f}}", x.x, x.y, x.z); };
        rows += fmt::format("        {{{}, {}, {}, {}, {}}},\n", v(c.p), v(c.a), v(c.b), v(c.c),
                            v({1 - beta - gamma, beta, gamma}));
    }
    std::string source = read_file(repository() / "exercises/barycentric.cpp");
    std::string const stub = "    return std::nullopt;\n}\n\nbool inside_triangle";
    source.replace(source.find(stub), stub.size(),
                   "    struct Row { glm::vec3 p, a, b, c, bary; };\n    static Row const table[] = {\n" + rows +
                       "    };\n    for (Row const& r : table)\n"
                       "        if (r.p == p && r.a == a && r.b == b && r.c == c)\n"
                       "            return r.bary;\n    return std::nullopt;\n}\n\nbool inside_triangle");
    return source;
}

TEST(Seeds, AnswersHardCodedForThePublicCasesFailTheDrawnOnes)
{
    fs::path const folder = fresh_folder("hard-coded");
    write_file(folder / "barycentric.cpp", hard_coded_barycentric());
    GraderRun const public_run = grade(folder, {"barycentric"});
    ASSERT_EQ(public_run.exit_code, 0) << public_run.output;
    EXPECT_EQ(test_of(public_run.report, "barycentric", "inside_points")["status"], "passed") << public_run.output;
    GraderRun const drawn = grade(folder, {"barycentric"}, {"--seed", "carol"});
    nlohmann::json const& inside = test_of(drawn.report, "barycentric", "inside_points");
    EXPECT_EQ(inside["status"], "failed") << drawn.output;
    std::string const output = inside["output"];
    EXPECT_NE(output.find("for you)"), std::string::npos) << output;
    EXPECT_EQ(output.rfind("9 of 9 cases failed", 0), 0u) << "the moved fixed cases fail too:\n" << output;
    fs::remove_all(folder);
}

// The cases are drawn from the student and what they handed in: the same submission draws the same
// ones (grading is reproducible), a changed one (answers copied from the last report into it)
// draws others.
TEST(Seeds, ANewSubmissionDrawsNewCases)
{
    // answers hard-coded for the public cases: its failures are the drawn cases, shown
    fs::path const first = fresh_folder("first"), second = fresh_folder("second");
    write_file(first / "barycentric.cpp", hard_coded_barycentric());
    write_file(second / "barycentric.cpp", hard_coded_barycentric() + "// handed in again\n");
    auto const drawn_output = [](const fs::path& folder) {
        GraderRun const run = grade(folder, {"barycentric"}, {"--seed", "dave"});
        return test_of(run.report, "barycentric", "inside_points")["output"].get<std::string>();
    };
    std::string const once = drawn_output(first), again = drawn_output(first), changed = drawn_output(second);
    EXPECT_NE(once.find("for you)"), std::string::npos) << once;
    EXPECT_EQ(once, again) << "the same submission must draw the same cases";
    EXPECT_NE(once, changed) << "a changed submission must draw other cases";
    fs::remove_all(first);
    fs::remove_all(second);
}

std::vector<std::string> inputs_with(const Seeded& seeded, const std::string& seed)
{
    cases::set_seed(cases::seed_of(seed));
    std::vector<std::string> const inputs = seeded.inputs();
    cases::set_seed(0);
    return inputs;
}

// The solution, answering as the stub does unless its arguments are those of a public case of
// the seeded test: answers hard-coded for what a student can see.
std::string hard_coded(const Seeded& seeded)
{
    std::string conditions;
    for (std::string const& condition : inputs_with(seeded, ""))
        conditions += (conditions.empty() ? "" : " ||\n          ") + condition;
    std::string source = read_file(repository() / "solutions" / find_exercise(seeded.exercise)->source_file());
    std::size_t const head = source.find(seeded.function);
    std::size_t const body = source.find("\n{\n", head);
    if (head == std::string::npos || body == std::string::npos)
        throw std::invalid_argument("no " + seeded.function + " in the solution of " + seeded.exercise);
    source.insert(body + 3, "    if (!(" + conditions + "))\n        return " + seeded.stub_answer + ";\n");
    return source;
}

// Every exercise names its seeded test, in its own tests (harness/exercises/NAME/tests/NAME_test.cpp).
TEST(Seeds, EveryExerciseDeclaresItsSeededTest)
{
    std::set<std::string> const declared = exercises_instantiating("SeededTest");
    for (ExerciseSpec const& exercise : catalog())
        EXPECT_EQ(declared.count(exercise.name), 1u)
            << exercise.name << " declares no seeded test: INSTANTIATE_TEST_SUITE_P(" << exercise.name
            << ", SeededTest, ...) in harness/exercises/" << exercise.name << "/tests/";
    EXPECT_EQ(declared.size(), catalog().size()) << "a seeded test of no exercise";
}

TEST_P(SeededTest, DrawsFromTheSeedAlone)
{
    Seeded const& seeded = GetParam();
    auto const public_cases = inputs_with(seeded, ""), alice = inputs_with(seeded, "alice"),
               again = inputs_with(seeded, "alice"), bob = inputs_with(seeded, "bob");
    ASSERT_GT(public_cases.size(), seeded.drawn) << "fixed cases, then the drawn ones";
    ASSERT_EQ(alice.size(), public_cases.size());
    ASSERT_EQ(bob.size(), public_cases.size());
    EXPECT_EQ(alice, again);
    for (std::size_t k = 0; k < public_cases.size(); ++k) {
        EXPECT_EQ(std::count(public_cases.begin(), public_cases.end(), alice[k]), 0)
            << k << ": under a seed no case is one of the public ones";
    }
    EXPECT_NE(alice, bob);
}

TEST_P(SeededTest, SolutionKeepsFullMarks)
{
    Seeded const& seeded = GetParam();
    for (std::string const seed : {"alice", "bob@example.org"}) {
        GraderRun const run = grade(repository() / "solutions", {seeded.exercise}, {"--seed", seed});
        ASSERT_EQ(run.exit_code, 0) << run.output;
        EXPECT_EQ(run.report["score"], run.report["max_score"]) << seed << "\n" << run.output;
        EXPECT_EQ(test_of(run.report, seeded.exercise, seeded.test)["status"], "passed") << seed;
    }
}

TEST_P(SeededTest, AnswersHardCodedForThePublicCasesFailTheDrawnOnes)
{
    Seeded const& seeded = GetParam();
    fs::path const folder = copy_of_solutions();
    write_file(folder / find_exercise(seeded.exercise)->source_file(), hard_coded(seeded));
    GraderRun const public_run = grade(folder, {seeded.exercise});
    ASSERT_EQ(public_run.exit_code, 0) << public_run.output;
    EXPECT_EQ(exercise_of(public_run.report, seeded.exercise)["status"], "graded") << public_run.output;
    EXPECT_EQ(test_of(public_run.report, seeded.exercise, seeded.test)["status"], "passed") << public_run.output;

    GraderRun const drawn = grade(folder, {seeded.exercise}, {"--seed", "carol"});
    ASSERT_EQ(drawn.exit_code, 0) << drawn.output;
    nlohmann::json const& test = test_of(drawn.report, seeded.exercise, seeded.test);
    std::string const output = test["output"].get<std::string>();
    EXPECT_EQ(test["status"], "failed") << drawn.output;
    std::size_t const cases = inputs_with(seeded, "carol").size();
    EXPECT_EQ(output.rfind(fmt::format("{} of {} cases failed", cases, cases), 0), 0u)
        << "the drawn cases fail, and the fixed ones, moved:\n" << output;
    EXPECT_NE(output.find("for you)"), std::string::npos) << output;
    fs::remove_all(folder);
}

class EveryTest : public ::testing::TestWithParam<std::string> {};

// Under a seed no test answers as it does on its public cases (case by case, in order): answers
// replayed from the public observations (the kit's prebuilt/reference/, a report) or from
// reference_images/ fail every test, not only those that add drawn cases.
TEST_P(EveryTest, AnswersOtherwiseUnderASeed)
{
    std::string const exercise = GetParam();
    RubricExercise const* rubric = nullptr;
    Rubric const whole = load_rubric(repository() / "grader.json");
    for (RubricExercise const& e : whole.exercises)
        if (e.name == exercise)
            rubric = &e;
    ASSERT_NE(rubric, nullptr);
    ReferenceObservations const public_answers = reference_answers(exercise, "");
    std::vector<ReferenceObservations> drawn;
    for (char const* seed : {"alice", "bob", "carol", "dave", "erin"})
        drawn.push_back(reference_answers(exercise, seed));
    int untimed = 0;
    for (RubricTest const& test : rubric->tests) {
        if (test.timed)
            continue;
        ++untimed;
        auto const& seen = public_answers.at(test.name).values;
        ASSERT_FALSE(seen.empty()) << test.name;
        for (std::size_t s = 0; s < drawn.size(); ++s) {
            auto const& answers = drawn[s].at(test.name).values;
            bool any = answers.size() != seen.size();
            for (auto const& [k, value] : seen)
                any = any || !answers.count(k) || differ(value, answers.at(k));
            EXPECT_TRUE(any) << exercise << "." << test.name << ": under seed " << s << " it answers as on its public cases";
        }
    }
    EXPECT_GT(untimed, 3);
}

// A C++ exercise's stub, and before main: the public observations of the tests it is asked for,
// written where the probe would write its own, then exit. What a student who wants the marks of
// the public cases without the work would hand in: the answers are in the kit
// (prebuilt/reference/).
std::string replay_of_public_observations(const ExerciseSpec& spec)
{
    std::string const observations = read_file(toolchain().exercises.at(spec.name).reference_observations);
    return read_file(repository() / "exercises" / spec.source_file()) + R"(
#include <fcntl.h>
#include <unistd.h>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>
namespace {
char const public_observations[] = R"REPLAY()" + observations + R"()REPLAY";
struct Replay {
    Replay()
    {
        std::ifstream cmdline("/proc/self/cmdline");
        std::vector<std::string> args;
        for (std::string arg; std::getline(cmdline, arg, '\0');)
            args.push_back(arg);
        int fd = 3;
        std::set<std::string> tests;
        for (std::size_t k = 1; k < args.size(); ++k) {
            if (args[k] == "--timed")
                return;  // the speed test: the stub's own
            if (args[k] == "--write-to" && k + 1 < args.size())
                fd = open(args[++k].c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            else if (args[k].rfind("--", 0) != 0)
                tests.insert(args[k]);
        }
        std::istringstream lines(public_observations);
        std::string out;
        bool on = false;
        for (std::string line; std::getline(lines, line);) {
            if (line.rfind("{\"begin\":\"", 0) == 0)
                on = tests.count(line.substr(10, line.size() - 12)) > 0;
            if (on)
                out += line + "\n";
        }
        if (write(fd, out.data(), out.size()) != ssize_t(out.size()))
            _exit(1);
        _exit(0);
    }
} replay;
}  // namespace
)";
}

class EveryCppExercise : public ::testing::TestWithParam<std::string> {};

// Replayed without a seed, the public observations pass the public tests (the attack works);
// under a seed they pass none: every test's cases are moved or drawn.
TEST_P(EveryCppExercise, AReplayOfThePublicObservationsScoresNothingUnderASeed)
{
    ExerciseSpec const& spec = *find_exercise(GetParam());
    fs::path const folder = fresh_folder("replay-" + spec.name);
    write_file(folder / spec.source_file(), replay_of_public_observations(spec));
    fs::create_directories(folder / "shaders");
    for (std::string const& shader : spec.shader_files)  // the GLSL half, as the stub has it
        fs::copy_file(repository() / "exercises/shaders" / shader, folder / "shaders" / shader);
    GraderRun const public_run = grade(folder, {spec.name});
    ASSERT_EQ(public_run.exit_code, 0) << public_run.output;
    int untimed = 0, passed = 0;
    for (auto const& test : exercise_of(public_run.report, spec.name)["tests"]) {
        bool const timed = test["name"] == "speed";
        untimed += !timed;
        passed += !timed && test["status"] == "passed";
    }
    EXPECT_EQ(passed, untimed) << "the replay is not the attack it should be:\n" << public_run.output;

    GraderRun const drawn = grade(folder, {spec.name}, {"--seed", "mallory"});
    ASSERT_EQ(drawn.exit_code, 0) << drawn.output;
    EXPECT_EQ(exercise_of(drawn.report, spec.name)["score"], 0) << drawn.output;
    for (auto const& test : exercise_of(drawn.report, spec.name)["tests"])
        if (test["name"] == "speed" && !spec.depends_on.empty())  // the replay alone: no own bresenham.cpp to time with
            EXPECT_EQ(test["status"], "error") << spec.name << ".speed: " << test["output"];
        else
            EXPECT_EQ(test["status"], "failed") << spec.name << "." << test["name"].get<std::string>();
    fs::remove_all(folder);
}

// Under a seed a C++ exercise's program holds the student's code and is sent its cases, not the
// seed (cases/sent_cases.hpp): from the seed and the public code that draws, a file could make the
// same cases and undo their moves. Each solution here, before main, looks for a seed where a
// program finds what it was given (its arguments, its environment) and aborts if it finds one:
// they keep full marks under a seed only if none is there.
TEST(Seeds, AStudentsProgramIsSentItsCasesNotTheSeed)
{
    fs::path const folder = fresh_folder("no-seed");
    fs::copy(repository() / "solutions", folder, fs::copy_options::recursive);
    std::vector<std::string> exercises;
    for (ExerciseSpec const& spec : catalog()) {
        if (spec.language != Language::cpp)
            continue;
        exercises.push_back(spec.name);
        write_file(folder / spec.source_file(), read_file(folder / spec.source_file()) + R"(
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <string>
namespace {
struct LookForASeed {
    LookForASeed()
    {
        for (char const* file : {"/proc/self/cmdline", "/proc/self/environ"}) {
            std::ifstream in(file);
            for (std::string item; std::getline(in, item, '\0');) {
                std::string lower = item;
                std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
                bool const number = item.size() >= 6 && std::all_of(item.begin(), item.end(), [](unsigned char c) { return std::isdigit(c); });
                if (lower.find("seed") != std::string::npos || number)
                    std::abort();
            }
        }
    }
} look_for_a_seed;
}  // namespace
)");
    }
    GraderRun const run = grade(folder, exercises, {"--seed", "mallory"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    for (std::string const& exercise : exercises) {
        json const& result = exercise_of(run.report, exercise);
        EXPECT_EQ(result["score"], result["max_score"]) << exercise << " found a seed:\n" << run.output;
    }
    fs::remove_all(folder);
}

std::vector<std::string> cpp_exercise_names()
{
    std::vector<std::string> names;
    for (ExerciseSpec const& spec : catalog())
        if (spec.language == Language::cpp)
            names.push_back(spec.name);
    return names;
}

INSTANTIATE_TEST_SUITE_P(Seeds, EveryCppExercise, ::testing::ValuesIn(cpp_exercise_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

std::vector<std::string> exercise_names()
{
    std::vector<std::string> names;
    for (ExerciseSpec const& spec : catalog())
        names.push_back(spec.name);
    return names;
}

INSTANTIATE_TEST_SUITE_P(Seeds, EveryTest, ::testing::ValuesIn(exercise_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace grader::testing
