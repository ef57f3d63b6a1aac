// Inputs drawn per student (cases/seed.hpp): under a seed every test's fixed cases are moved by a
// drawn symmetry (cases/variation.hpp) and one test per exercise adds cases drawn anew; they differ
// from seed to seed and are the same in the grader and the test program; the solutions, and the
// correct implementations written differently, keep full marks under any seed (the reference is
// run again on them); no test answers as its public cases do, so that answers hard-coded for the
// public cases, or replayed from the public observations, fail. The first tests show it on
// barycentric, the parameterised ones on every exercise.
#include "support/grader_fixture.hpp"
#include "support/reference_answers.hpp"

#include "catalog/catalog.hpp"
#include "exercises/barycentric/barycentric_cases.hpp"
#include "exercises/bresenham/bresenham_cases.hpp"
#include "cases/find_test.hpp"
#include "exercises/matrices/matrices_cases.hpp"
#include "exercises/normals/normals_cases.hpp"
#include "exercises/env_mapping/env_mapping_cases.hpp"
#include "exercises/parallax/parallax_cases.hpp"
#include "exercises/phong/phong_cases.hpp"
#include "exercises/scanline/scanline_cases.hpp"
#include "cases/seed.hpp"
#include "cases/variation.hpp"
#include "grade/grade_submission.hpp"
#include "judge/judge_exercise.hpp"
#include "rubric/rubric.hpp"
#include "toolchain/toolchain.hpp"
#include "images/png_files.hpp"
#include "exercises/tangent_space/tangent_space_cases.hpp"
#include "exercises/uv_grid/uv_grid_cases.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <functional>
#include <map>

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
        GraderRun const run = grade(repository() / "tests/submissions/alternatives", {}, {"--seed", seed});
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
TEST(Seeds, TheStubsScoreNothingUnderAnySeed)
{
    for (std::string const seed : {"alice", "bob@example.org", "carol", "dave", "erin", "frank"}) {
        GraderRun const run = grade(repository() / "exercises", {}, {"--seed", seed});
        ASSERT_EQ(run.exit_code, 0) << run.output;
        EXPECT_EQ(run.report["score"], 0) << seed << "\n" << run.output;
    }
}

// Each render's scene under the current seed, one line per render: what the seed moves.
std::string show(glm::vec3 v) { return fmt::format("({}, {}, {})", v.x, v.y, v.z); }

// the scenes of the C++ exercises' renders: a mesh seen from an eye, lit by a light (MeshView)
template <class RenderTest>
std::vector<std::string> eyes_and_lights(const std::vector<RenderTest>& tests)
{
    std::vector<std::string> scenes;
    for (auto const& t : tests)
        scenes.push_back(show(t.view.eye) + show(t.view.light));
    return scenes;
}

std::map<std::string, std::function<std::vector<std::string>()>> const render_scenes = {
    {"phong",
     [] {
         std::vector<std::string> scenes;
         for (auto const& t : cases::phong::render_tests())
             scenes.push_back(show(t.scene.eye) + show(t.scene.lights[0].position) + show(t.scene.model[0]));
         return scenes;
     }},
    {"parallax",
     [] {
         std::vector<std::string> scenes;
         for (auto const& t : cases::parallax::render_tests())
             scenes.push_back(fmt::format("{} {}", t.view_degrees, t.azimuth_degrees));
         return scenes;
     }},
    {"env_mapping",
     [] {
         std::vector<std::string> scenes;
         for (auto const& t : cases::env_mapping::render_tests())
             scenes.push_back(show(t.eye) + show(t.target));
         return scenes;
     }},
    {"tangent_space", [] { return eyes_and_lights(cases::tangent_space::render_tests()); }},
    {"normals", [] { return eyes_and_lights(cases::normals::render_tests()); }},
    {"uv_grid", [] { return eyes_and_lights(cases::uv_grid::render_tests()); }},
};

std::vector<std::string> scenes_with(const std::string& exercise, const std::string& seed)
{
    cases::set_seed(cases::seed_of(seed));
    std::vector<std::string> const scenes = render_scenes.at(exercise)();
    cases::set_seed(0);
    return scenes;
}

// Without a seed the renders are those of reference_images/; under one, each is moved by a drawn
// amount, so that an image replayed from reference_images/ is wrong, and is a seeded test (its
// reference rendered again).
TEST(Seeds, EveryRendersSceneIsDrawnFromTheSeed)
{
    for (auto const& [exercise, scenes] : render_scenes) {
        auto const public_scenes = scenes_with(exercise, ""), alice = scenes_with(exercise, "alice"),
                   again = scenes_with(exercise, "alice"), bob = scenes_with(exercise, "bob");
        ASSERT_FALSE(public_scenes.empty()) << exercise;
        EXPECT_EQ(alice, again) << exercise;
        for (std::size_t k = 0; k < public_scenes.size(); ++k) {
            EXPECT_NE(alice[k], public_scenes[k]) << exercise << " " << k;
            EXPECT_NE(alice[k], bob[k]) << exercise << " " << k;
        }
    }
    for (ExerciseSpec const& spec : catalog())
        if (spec.renders)
            EXPECT_EQ(std::count_if(spec.tests.begin(), spec.tests.end(), [](auto const& t) { return t.rfind("render_", 0) == 0; }) > 0,
                      render_scenes.count(spec.name) == 1)
                << spec.name << ": its renders' scenes are not checked here";
    EXPECT_EQ(render_scenes.size(), 6u);
}

// The draw depends on the reference solutions, which students do not have: with the kit's code
// alone nobody can work out a submission's cases or scenes before it is graded, and grind a
// comment for a favourable one (red team 14). The same files and solutions draw the same.
TEST(Seeds, TheDrawDependsOnSolutionsStudentsDoNotHave)
{
    fs::path const root = fresh_folder("drawing-seed");
    fs::copy(repository() / "exercises", root / "submission", fs::copy_options::recursive);
    fs::copy(repository() / "solutions", root / "solutions", fs::copy_options::recursive);
    std::uint64_t const drawn = drawing_seed("alice", root / "submission", root / "solutions");
    EXPECT_EQ(drawing_seed("alice", root / "submission", root / "solutions"), drawn);
    EXPECT_NE(drawing_seed("bob", root / "submission", root / "solutions"), drawn);
    EXPECT_EQ(drawing_seed("", root / "submission", root / "solutions"), 0u);
    std::uint64_t const in_a_kit = drawing_seed("alice", root / "submission", root / "no-solutions");
    EXPECT_NE(in_a_kit, drawn) << "the kit's draw is not the instructor's";
    write_file(root / "solutions/bresenham.cpp", read_file(root / "solutions/bresenham.cpp") + "// another reference\n");
    EXPECT_NE(drawing_seed("alice", root / "submission", root / "solutions"), drawn);
    write_file(root / "submission/bresenham.cpp", read_file(root / "submission/bresenham.cpp") + "// a comment\n");
    EXPECT_NE(drawing_seed("alice", root / "submission", root / "no-solutions"), in_a_kit);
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
    fs::path const out = fresh_folder("seeded-renders");
    PngFiles const png(GRADER_TEST_PNG_MODULE);
    for (fs::path const source : {repository() / "solutions", repository() / "exercises"}) {
        bool const solution = source.filename() == "solutions";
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

// Every exercise's seeded test. `inputs` gives, for each of its cases under the current seed, the
// condition (in the language of the exercise's file) that the tested function's arguments are
// that case's; `function` starts the tested function's definition in the solution, and
// `stub_answer` is what the stub returns.
struct Seeded {
    std::string exercise, test, function, stub_answer;
    std::size_t drawn;
    std::function<std::vector<std::string>()> inputs;
};

void PrintTo(const Seeded& seeded, std::ostream* out) { *out << seeded.exercise << "." << seeded.test; }

// C++ literals that give the same floats back, and GLSL comparisons within 1e-6
std::string cpp(float x) { return fmt::format("{:.9e}f", x); }
std::string cpp(glm::vec2 v) { return fmt::format("glm::vec2({}, {})", cpp(v.x), cpp(v.y)); }
std::string cpp(glm::vec3 v) { return fmt::format("glm::vec3({}, {}, {})", cpp(v.x), cpp(v.y), cpp(v.z)); }
std::string cpp(glm::ivec2 v) { return fmt::format("glm::ivec2({}, {})", v.x, v.y); }
std::string cpp(glm::mat3 m) { return fmt::format("glm::mat3({}, {}, {})", cpp(m[0]), cpp(m[1]), cpp(m[2])); }
std::string glsl(const std::string& name, float x) { return fmt::format("abs({} - {:.9e}) < 1e-6", name, x); }
std::string glsl(const std::string& name, glm::vec2 v) { return fmt::format("distance({}, vec2({:.9e}, {:.9e})) < 1e-6", name, v.x, v.y); }
std::string glsl(const std::string& name, glm::vec3 v)
{
    return fmt::format("distance({}, vec3({:.9e}, {:.9e}, {:.9e})) < 1e-6", name, v.x, v.y, v.z);
}

template <class Test, class Each>
std::vector<std::string> each_case(const std::vector<Test>& tests, const std::string& name, Each each)
{
    std::vector<std::string> conditions;
    Test const& test = cases::find_test(tests, name);
    if constexpr (std::is_same_v<Test, cases::bresenham::Test>)
        for (auto const& c : test.lines) conditions.push_back(each(c));
    else if constexpr (std::is_same_v<Test, cases::normals::Test>)
        for (auto const& c : test.meshes) conditions.push_back(each(c));
    else if constexpr (std::is_same_v<Test, cases::uv_grid::Test>)
        for (auto const& c : test.grids) conditions.push_back(each(c));
    else if constexpr (std::is_same_v<Test, cases::tangent_space::Test>)
        for (auto const& c : test.triangles) conditions.push_back(each(c));
    else
        for (auto const& c : test.cases) conditions.push_back(each(c));
    return conditions;
}

std::vector<Seeded> seeded_tests()
{
    return {
        {"barycentric", "inside_points", "std::optional<glm::vec3> barycentric(", "std::nullopt", 4,
         [] {
             return each_case(cases::barycentric::tests(), "inside_points", [](auto const& c) {
                 return fmt::format("p == {} && a == {} && b == {} && c == {}", cpp(c.p), cpp(c.a), cpp(c.b), cpp(c.c));
             });
         }},
        {"bresenham", "all_octants", "std::vector<glm::ivec2> bresenham(", "{}", 4,
         [] {
             return each_case(cases::bresenham::tests(), "all_octants",
                              [](auto const& line) { return fmt::format("p0 == {} && p1 == {}", cpp(line.p0), cpp(line.p1)); });
         }},
        {"scanline", "table_basic", "std::vector<Span> scanline_table(", "{}", 2,
         [] {
             return each_case(cases::scanline::tests(), "table_basic", [](auto const& c) {
                 auto const& t = c.triangles.front();
                 return fmt::format("p0 == {} && p1 == {} && p2 == {}", cpp(t.v0.pixel), cpp(t.v1.pixel), cpp(t.v2.pixel));
             });
         }},
        {"matrices", "model_matrix", "glm::mat4 model_matrix(", "glm::mat4(0.0f)", 2,
         [] {
             return each_case(cases::matrices::tests(), "model_matrix", [](auto const& c) {
                 return fmt::format("t == {} && R == {} && s == {}", cpp(c.t), cpp(c.R), cpp(c.s));
             });
         }},
        {"phong", "phong_all_terms", "vec3 phong(", "vec3(0.0)", 2,
         [] {
             return each_case(cases::phong::unit_tests(), "phong_all_terms", [](auto const& c) {
                 return fmt::format("{} && {} && {} && {} && {} && {} && {} && {} && {}", glsl("N", c.N), glsl("L", c.L),
                                    glsl("V", c.V), glsl("light_color", c.light_color), glsl("albedo", c.albedo),
                                    glsl("ka", c.ka), glsl("kd", c.kd), glsl("ks", c.ks), glsl("shininess", c.shininess));
             });
         }},
        {"normals", "irregular_mesh", "std::vector<glm::vec3> vertex_normals(", "{}", 2,
         [] {
             return each_case(cases::normals::tests(), "irregular_mesh", [](auto const& mesh) {
                 std::size_t const middle = mesh.position.size() / 2;
                 return fmt::format("position.size() == {}u && connectivity.size() == {}u && "
                                    "glm::distance(position[{}], {}) < 1e-6f && glm::distance(position.back(), {}) < 1e-6f",
                                    mesh.position.size(), mesh.connectivity.size(), middle, cpp(mesh.position[middle]),
                                    cpp(mesh.position.back()));
             });
         }},
        {"uv_grid", "counts_and_layout", "Mesh parametric_grid(", "{}", 2,
         [] {
             return each_case(cases::uv_grid::tests(), "counts_and_layout", [](auto const& grid) {
                 return fmt::format("Nu == {} && Nv == {} && glm::distance(S(0.3f, 0.7f), {}) < 1e-6f", grid.Nu, grid.Nv,
                                    cpp(grid.surface.S(0.3f, 0.7f)));
             });
         }},
        {"tangent_space", "triangle_tangent", "std::optional<std::pair<glm::vec3, glm::vec3>> triangle_tangent(",
         "std::nullopt", 2,
         [] {
             return each_case(cases::tangent_space::tests(), "triangle_tangent", [](auto const& c) {
                 return fmt::format("p0 == {} && p1 == {} && p2 == {} && uv0 == {} && uv1 == {} && uv2 == {}", cpp(c.p0),
                                    cpp(c.p1), cpp(c.p2), cpp(c.uv0), cpp(c.uv1), cpp(c.uv2));
             });
         }},
        {"env_mapping", "refract_basic", "vec3 refracted_direction(", "vec3(0.0)", 2,
         [] {
             return each_case(cases::env_mapping::unit_tests(), "refract_basic", [](auto const& c) {
                 return fmt::format("{} && {} && {}", glsl("I", c.I), glsl("N", c.N), glsl("eta", c.eta));
             });
         }},
        {"parallax", "parallax_offset", "vec2 parallax_uv(", "vec2(0.0)", 3,
         [] {
             return each_case(cases::parallax::unit_tests(), "parallax_offset", [](auto const& c) {
                 return fmt::format("{} && {} && {}", glsl("uv", c.uv), glsl("V_tangent", c.V), glsl("height_scale", c.height_scale));
             });
         }},
    };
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

class SeededTest : public ::testing::TestWithParam<Seeded> {};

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

INSTANTIATE_TEST_SUITE_P(Seeds, SeededTest, ::testing::ValuesIn(seeded_tests()),
                         [](const ::testing::TestParamInfo<Seeded>& info) { return info.param.exercise; });

}  // namespace
}  // namespace grader::testing
