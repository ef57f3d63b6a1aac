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
#include "exercises/env_mapping/env_mapping_cases.hpp"
#include "exercises/matrices/matrices_cases.hpp"
#include "exercises/normals/normals_cases.hpp"
#include "exercises/parallax/parallax_cases.hpp"
#include "exercises/phong/phong_cases.hpp"
#include "exercises/scanline/scanline_cases.hpp"
#include "exercises/tangent_space/tangent_space_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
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
    for (char const* seed : seeds) {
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

// Red team 8 recognised a moved case among the public ones by trying each rotation that sends the
// axes to one another, each mirror and each whole period, and answered with the public answer
// moved the same way: 105 of 253 points. That needs every case of a test to be a public case up to
// those symmetries. What they all keep is the set of a case's numbers' magnitudes (a signed
// permutation moves a coordinate's sign and place, a cycle a channel's place, a mirror of the
// canvas x to 15 - x) and of their fractional parts (a whole period): a case whose either set is a
// public case's may be replayed. Under a seed, no test may be made only of those, but the ones
// whose answers the contract fixes (barycentric's degenerate triangles) and the ones a replay
// cannot answer without doing the work (uv_grid calls S(u, v); bresenham: KeyedTables above).
using Signature = std::vector<double>;

// Its numbers, but those under a key in `ignored`.
void numbers_of(const nlohmann::json& j, const std::set<std::string>& ignored, std::vector<double>& numbers)
{
    if (j.is_number())
        numbers.push_back(j.get<double>());
    if (j.is_array())
        for (auto const& element : j)
            numbers_of(element, ignored, numbers);
    if (j.is_object())
        for (auto const& [key, value] : j.items())
            if (!ignored.count(key))
                numbers_of(value, ignored, numbers);
}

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
};

std::vector<Signature> signatures(const nlohmann::json& c, const nlohmann::json& test, const CaseList& list)
{
    std::vector<double> numbers;
    numbers_of(c, list.ignored(test), numbers);
    std::vector<Signature> s(1);
    for (double x : numbers)
        s[0].push_back(std::abs(x));
    if (list.periods) {
        s.emplace_back();
        for (double x : numbers)
            s.back().push_back(x - std::floor(x));
    }
    for (int size : {list.canvas.x, list.canvas.y}) {  // x to width - 1 - x, or y to height - 1 - y
        if (size == 0)
            continue;
        s.emplace_back();
        for (double x : numbers)
            s.back().push_back(std::min(std::abs(x), std::abs(size - 1 - x)));
    }
    for (Signature& signature : s)
        std::sort(signature.begin(), signature.end());
    return s;
}

std::vector<CaseList> const case_lists = {
    {"barycentric", [] { return nlohmann::json(cases::barycentric::tests()); }},
    {"scanline", [] { return nlohmann::json(cases::scanline::tests()); }, {cases::scanline::canvas_width, cases::scanline::canvas_height}},
    {"matrices", [] { return nlohmann::json(cases::matrices::tests()); }},
    {"normals", [] { return nlohmann::json(cases::normals::tests()); }},
    {"tangent_space", [] { return nlohmann::json(cases::tangent_space::tests()); }},
    {"phong", [] { return nlohmann::json(cases::phong::unit_tests()); }, glm::ivec2(0), false,
     [](const nlohmann::json& test) {
         if (test["function"] == int(cases::phong::Function::phong))  // its distances are no input of it
             return std::set<std::string>{"light_color", "distance", "limit"};
         return std::set<std::string>{"light_color"};
     }},
    {"env_mapping", [] { return nlohmann::json(cases::env_mapping::unit_tests()); }},
    {"parallax", [] { return nlohmann::json(cases::parallax::unit_tests()); }, glm::ivec2(0), true},
};

// The cases of a test as data: every array of its JSON but its name's.
std::vector<nlohmann::json> cases_of(const nlohmann::json& test)
{
    std::vector<nlohmann::json> found;
    for (auto const& [key, value] : test.items())
        if (value.is_array())
            for (auto const& c : value)
                found.push_back(c);
    return found;
}

TEST(KeyedTables, NoTestIsMadeOnlyOfPublicCasesUpToASymmetry)
{
    for (CaseList const& list : case_lists) {
        std::map<std::string, std::set<Signature>> seen;  // by test
        for (auto const& test : tests_under("", list.tests))
            for (auto const& c : cases_of(test))
                for (Signature const& s : signatures(c, test, list))
                    seen[test["name"]].insert(s);
        for (char const* seed : seeds)
            for (auto const& test : tests_under(seed, list.tests)) {
                std::string const name = test["name"];
                if (list.exercise == "barycentric" && name == "degenerate")
                    continue;
                bool every_case_seen = true;
                for (auto const& c : cases_of(test)) {
                    auto const s = signatures(c, test, list);
                    bool const one_seen = std::any_of(s.begin(), s.end(), [&](const Signature& x) { return seen[name].count(x) > 0; });
                    every_case_seen = every_case_seen && one_seen;
                }
                EXPECT_FALSE(every_case_seen) << list.exercise << "." << name << ", seed " << seed
                                              << ": every case is a public one up to a symmetry";
            }
    }
}

}  // namespace
}  // namespace grader::testing
