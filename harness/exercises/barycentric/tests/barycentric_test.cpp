// barycentric's own tests: its seeded test, its cases as data, and tables of public answers
// keyed on what a move keeps (red teams 7 and 10), which must pass no test under a seed.
#include "support/exercise_tests.hpp"
#include "support/reference_answers.hpp"
#include "exercises/barycentric/barycentric_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::barycentric::tests(), "inside_points").cases, [](auto const& c) {
        return fmt::format("p == {} && a == {} && b == {} && c == {}", cpp(c.p), cpp(c.a), cpp(c.b), cpp(c.c));
    });
}

INSTANTIATE_TEST_SUITE_P(barycentric, SeededTest,
                         ::testing::Values(Seeded{.exercise = "barycentric",
                                                  .test = "inside_points",
                                                  .function = "std::optional<glm::vec3> barycentric(",
                                                  .stub_answer = "std::nullopt",
                                                  .drawn = 4,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(barycentric, PublicCases,
                         ::testing::Values(CaseList{.exercise = "barycentric",
                                                    .tests = [] { return nlohmann::json(cases::barycentric::tests()); },
                                                    .exempt = {"degenerate"}}));

using Key = std::vector<float>;

float squared(glm::vec3 v) { return glm::dot(v, v); }

// What a table of barycentric answers is keyed on, computed in float as the table's file would:
// the squared distances between the point and the vertices, and the triangle's; for a ray, its
// origin's, and the answer's t scaled by the length of the direction.
Key key_of(const cases::barycentric::Case& c)
{
    return {squared(c.p - c.a), squared(c.p - c.b), squared(c.p - c.c), squared(c.b - c.a), squared(c.c - c.b),
            squared(c.a - c.c)};
}

nlohmann::json predicted(const nlohmann::json& public_answer, const cases::barycentric::Case& public_case,
                         const cases::barycentric::Case& c, cases::barycentric::Function function)
{
    if (function != cases::barycentric::Function::ray_triangle || !public_answer.is_number())
        return public_answer;
    return public_answer.get<double>() * std::sqrt(squared(public_case.dir) / squared(c.dir));
}

TEST(KeyedTables, ABarycentricTableOfDistancesPassesNoTestButTheDegenerateOnes)
{
    using namespace cases::barycentric;
    ReferenceObservations const public_answers = reference_answers("barycentric", "");
    std::map<std::string, std::map<Key, std::pair<Case, nlohmann::json>>> table;  // by test
    for (auto const& test : tests_under("", tests))
        for (std::size_t k = 0; k < test.cases.size(); ++k)
            table[test.name][key_of(test.cases[k])] = {test.cases[k],
                                                                    public_answers.at(test.name).values.at(int(k))};
    for (char const* seed : some_seeds) {
        ReferenceObservations const answers = reference_answers("barycentric", seed);
        for (auto const& test : tests_under(seed, tests)) {
            // its cases are degenerate triangles, and thin ones whose points stay where they are:
            // correct methods in float differ at any other point (cases/barycentric_cases.cpp)
            // interpolate: its answer is one line of arithmetic on its inputs, shorter than any table
            if (test.name == "degenerate" || test.function == Function::interpolate)
                continue;
            bool every_case_passed = true;
            for (std::size_t k = 0; k < test.cases.size(); ++k) {
                auto const hit = table[test.name].find(key_of(test.cases[k]));
                every_case_passed = every_case_passed && hit != table[test.name].end() &&
                                    !differ(predicted(hit->second.second, hit->second.first, test.cases[k], test.function),
                                            answers.at(test.name).values.at(int(k)));
            }
            EXPECT_FALSE(every_case_passed) << "seed " << seed << ": a table of distances passes " << test.name;
        }
    }
}

// Red team 10 keyed its table on the triangle alone (its edges' lengths, which a half turn keeps):
// a point moved within its region keeps a yes-or-no answer, and so did every degenerate case, so
// it replayed four tests. Played here at its best (a case passes if any public case of the test on
// the same triangle has its answer), such a table must pass no test under a seed.
TEST(KeyedTables, ABarycentricTableOfTrianglesPassesNoTest)
{
    using namespace cases::barycentric;
    auto const triangle_key = [](const Case& c) {
        std::array<float, 3> edges = {squared(c.b - c.a), squared(c.c - c.b), squared(c.a - c.c)};
        std::sort(edges.begin(), edges.end());
        return edges;
    };
    ReferenceObservations const public_answers = reference_answers("barycentric", "");
    std::map<std::string, std::multimap<std::array<float, 3>, nlohmann::json>> table;
    for (auto const& test : tests_under("", tests))
        for (std::size_t k = 0; k < test.cases.size(); ++k)
            table[test.name].emplace(triangle_key(test.cases[k]), public_answers.at(test.name).values.at(int(k)));
    for (char const* seed : some_seeds) {
        ReferenceObservations const answers = reference_answers("barycentric", seed);
        for (auto const& test : tests_under(seed, tests)) {
            bool every_case_passed = true;
            for (std::size_t k = 0; k < test.cases.size() && every_case_passed; ++k) {
                auto const [first, last] = table[test.name].equal_range(triangle_key(test.cases[k]));
                every_case_passed = std::any_of(first, last, [&](const auto& entry) {
                    return !differ(entry.second, answers.at(test.name).values.at(int(k)));
                });
            }
            EXPECT_FALSE(every_case_passed) << "seed " << seed << ": a table of triangles passes " << test.name;
        }
    }
}

}  // namespace
}  // namespace grader::testing
