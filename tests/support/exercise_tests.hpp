// What an exercise's own tests (harness/exercises/NAME/tests/NAME_test.cpp, named by TESTS in its
// grader_exercise()) give the suite's tests of every exercise: its seeded test (`Seeded`, for
// SeededTest in seed_test.cpp) and its cases as data (`CaseList`, for PublicCases in
// keyed_tables_test.cpp). Each is instantiated in the exercise's file, with the exercise's name:
//   INSTANTIATE_TEST_SUITE_P(barycentric, SeededTest, ::testing::Values(Seeded{...}), seeded_name);
#pragma once

#include "cases/seed.hpp"

#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

namespace grader::testing {

// The seeds the tests of moved cases try.
inline char const* const some_seeds[] = {"alice", "bob", "carol", "dave"};

// The tests of a case file under a seed ("": the public ones).
template <class Tests>
auto tests_under(const std::string& seed, Tests tests)
{
    cases::set_seed(cases::seed_of(seed));
    auto const made = tests();
    cases::set_seed(0);
    return made;
}

// An exercise's seeded test: the one that, under a seed, adds `drawn` cases drawn anew. `inputs`
// gives, for each of its cases under the current seed, the condition (in the language of the
// exercise's file) that the tested function's arguments are that case's; `function` starts the
// tested function's definition in the solution, and `stub_answer` is what the stub returns.
struct Seeded {
    std::string exercise, test, function, stub_answer;
    std::size_t drawn;
    std::function<std::vector<std::string>()> inputs;
};
inline void PrintTo(const Seeded& seeded, std::ostream* out) { *out << seeded.exercise << "." << seeded.test; }
inline std::string seeded_name(const ::testing::TestParamInfo<Seeded>& info) { return info.param.test; }
class SeededTest : public ::testing::TestWithParam<Seeded> {};

// `each` of a test's cases (its conditions).
template <class Cases, class Each>
std::vector<std::string> each_of(const Cases& cases, Each each)
{
    std::vector<std::string> conditions;
    for (auto const& c : cases)
        conditions.push_back(each(c));
    return conditions;
}

// C++ literals that give the same floats back, and GLSL comparisons within 1e-6
std::string cpp(float x);
std::string cpp(glm::vec2 v);
std::string cpp(glm::vec3 v);
std::string cpp(glm::ivec2 v);
std::string cpp(glm::mat3 m);
std::string glsl(const std::string& name, float x);
std::string glsl(const std::string& name, glm::vec2 v);
std::string glsl(const std::string& name, glm::vec3 v);

// An exercise's renders' scenes under the current seed, one line a render: what the seed moves
// (RenderScenes in seed_test.cpp). Every exercise with render_* tests declares them.
struct Scenes {
    std::string exercise;
    std::function<std::vector<std::string>()> scenes;
};
inline void PrintTo(const Scenes& scenes, std::ostream* out) { *out << scenes.exercise; }
class RenderScenes : public ::testing::TestWithParam<Scenes> {};
std::string show(glm::vec3 v);
// the scenes of the C++ exercises' renders: a mesh seen from an eye, lit by a light (MeshView)
template <class RenderTest>
std::vector<std::string> eyes_and_lights(const std::vector<RenderTest>& tests)
{
    std::vector<std::string> scenes;
    for (auto const& t : tests)
        scenes.push_back(show(t.view.eye) + show(t.view.light));
    return scenes;
}

// The exercises that instantiate the parameterised suite `suite` (SeededTest, RenderScenes):
// the prefixes of its instantiations.
std::set<std::string> exercises_instantiating(const std::string& suite);

// An exercise's tests as data, for the test that no test is made only of public cases up to a
// symmetry (keyed_tables_test.cpp): an exercise whose answers a replay cannot give without doing
// the work (uv_grid calls S(u, v)) declares none.
struct CaseList {
    std::string exercise;
    std::function<nlohmann::json()> tests;  // as data, under the seed set
    glm::ivec2 canvas{0};                   // scanline's: its mirrors
    bool periods = false;                   // parallax's: whole periods of the height map
    // a test's inputs that its answers do not depend on, or scale with (phong's light colour: red
    // team 8 divided it out)
    std::function<std::set<std::string>(const nlohmann::json& test)> ignored = [](const nlohmann::json&) {
        return std::set<std::string>{};
    };
    // tests whose every answer the contract fixes (barycentric's degenerate), or that have no cases
    // as data (normals' speed: its meshes are drawn as it runs)
    std::set<std::string> exempt = {};
};
inline void PrintTo(const CaseList& list, std::ostream* out) { *out << list.exercise; }
class PublicCases : public ::testing::TestWithParam<CaseList> {};

}  // namespace grader::testing
