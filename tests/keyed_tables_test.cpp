// Tables keyed on what a move keeps (red team 7): a file that answers from a table of the public
// answers, keyed not on the raw inputs (every move changes those) but on what a move used to leave
// as it was: a line's shape, a point's and a triangle's squared distances (a half turn keeps them
// bit for bit), a ratio distance / limit, a colour's channels one by one. Under a seed such a table
// must pass no test, but those whose every answer the contract fixes. Each test below plays that
// table against the cases a seed draws and the reference's answers to them.
#include "support/grader_fixture.hpp"
#include "support/reference_answers.hpp"

#include "cases/seed.hpp"
#include "exercises/barycentric/barycentric_cases.hpp"
#include "exercises/bresenham/bresenham_cases.hpp"
#include "exercises/phong/phong_cases.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace grader::testing {
namespace {

char const* const seeds[] = {"alice", "bob", "carol", "dave"};

// The tests of a case file under a seed ("": the public ones).
template <class Tests>
auto tests_under(const std::string& seed, Tests tests)
{
    cases::set_seed(cases::seed_of(seed));
    auto const made = tests();
    cases::set_seed(0);
    return made;
}

// A table of every shape p1 - p0 in [-40, 40]^2 (red team 7's, made offline), and of the public
// lines' shapes: it answers a line whose shape it holds (translated). Under a seed every test but
// the one of lines of one step or none has a line it does not hold.
TEST(KeyedTables, ABresenhamTableOfShapesMissesALineOfEveryTest)
{
    auto const public_tests = tests_under("", cases::bresenham::tests);
    std::set<std::pair<int, int>> public_shapes;
    for (auto const& test : public_tests)
        for (auto const& line : test.lines)
            public_shapes.insert({line.p1.x - line.p0.x, line.p1.y - line.p0.y});
    for (char const* seed : seeds) {
        for (auto const& test : tests_under(seed, cases::bresenham::tests)) {
            if (test.name == "single_pixel" || test.lines.empty())  // one step or none: fixed; speed: timed
                continue;
            bool every_line_held = true;
            for (auto const& line : test.lines) {
                glm::ivec2 const d = line.p1 - line.p0;
                bool const held = std::max(std::abs(d.x), std::abs(d.y)) <= 40 || public_shapes.count({d.x, d.y});
                every_line_held = every_line_held && held;
            }
            EXPECT_FALSE(every_line_held) << "seed " << seed << ": a table of shapes answers every line of " << test.name;
        }
    }
}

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
    for (char const* seed : seeds) {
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

// Phong's factors: attenuation keyed on the ratio distance / limit, fog and toon channel by
// channel (the ratio, the colour's channel, the fog's; the channel and the levels).
std::vector<Key> keys_of(const cases::phong::Case& c, cases::phong::Function function)
{
    using cases::phong::Function;
    float const ratio = c.limit > 0 ? c.distance / c.limit : 0;
    if (function == Function::attenuation)
        return {{ratio}};
    std::vector<Key> keys;
    for (int k = 0; k < 3; ++k)
        keys.push_back(function == Function::fog ? Key{ratio, c.color[k], c.fog_color[k]} : Key{c.color[k], c.levels});
    return keys;
}

TEST(KeyedTables, APhongTableOfRatiosAndChannelsPassesNoFactorTest)
{
    using namespace cases::phong;
    ReferenceObservations const public_answers = reference_answers("phong", "");
    std::map<std::string, std::map<Key, double>> table;  // by test: a factor, or one channel of a colour
    for (UnitTest const& test : tests_under("", unit_tests)) {
        if (test.function == Function::phong)
            continue;
        for (std::size_t k = 0; k < test.cases.size(); ++k) {
            nlohmann::json const& answer = public_answers.at(test.name).values.at(int(k));
            std::vector<Key> const keys = keys_of(test.cases[k], test.function);
            for (std::size_t channel = 0; channel < keys.size(); ++channel)
                table[test.name][keys[channel]] = answer.is_array() ? answer[channel].get<double>() : answer.get<double>();
        }
    }
    int tests_seen = 0;
    for (char const* seed : seeds) {
        ReferenceObservations const answers = reference_answers("phong", seed);
        for (UnitTest const& test : tests_under(seed, unit_tests)) {
            if (test.function == Function::phong)
                continue;
            ++tests_seen;
            bool every_case_passed = true;
            for (std::size_t k = 0; k < test.cases.size(); ++k) {
                nlohmann::json const& answer = answers.at(test.name).values.at(int(k));
                std::vector<Key> const keys = keys_of(test.cases[k], test.function);
                for (std::size_t channel = 0; channel < keys.size(); ++channel) {
                    auto const hit = table[test.name].find(keys[channel]);
                    every_case_passed = every_case_passed && hit != table[test.name].end() &&
                                        !differ(hit->second, answer.is_array() ? answer[channel] : answer);
                }
            }
            EXPECT_FALSE(every_case_passed) << "seed " << seed << ": a table of ratios and channels passes " << test.name;
        }
    }
    EXPECT_EQ(tests_seen, 3 * int(std::size(seeds)));  // attenuation, fog, toon
}

}  // namespace
}  // namespace grader::testing
