// Tables keyed on what a move keeps (red teams 7 and 8): a file that answers from a table of the
// public answers, keyed not on the raw inputs (every move changes those) but on what a move used
// to leave as it was. The tables aimed at one exercise are among its own tests
// (harness/exercises/NAME/tests/NAME_test.cpp: bresenham's shapes, barycentric's distances and
// triangles, phong's ratios and channels); here is the one that any exercise's cases meet.
#include "support/exercise_tests.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace grader::testing {
namespace {

// Red team 8 recognised a moved case among the public ones by trying each rotation that sends the
// axes to one another, each mirror and each whole period, and answered with the public answer
// moved the same way: 105 of 253 points. That needs every case of a test to be a public case up to
// those symmetries. What they all keep is the set of a case's numbers' magnitudes (a signed
// permutation moves a coordinate's sign and place, a cycle a channel's place, a mirror of the
// canvas x to 15 - x) and of their fractional parts (a whole period): a case whose either set is a
// public case's may be replayed. Under a seed, no test may be made only of those, but the ones
// whose answers the contract fixes (barycentric's degenerate triangles) and the ones a replay
// cannot answer without doing the work (uv_grid calls S(u, v); bresenham: its own table of shapes).
// Each exercise lists its cases as data (CaseList) in its own tests.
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

TEST_P(PublicCases, NoTestIsMadeOnlyOfThemUpToASymmetry)
{
    CaseList const& list = GetParam();
    std::map<std::string, std::set<Signature>> seen;  // by test
    for (auto const& test : tests_under("", list.tests))
        for (auto const& c : cases_of(test))
            for (Signature const& s : signatures(c, test, list))
                seen[test["name"]].insert(s);
    ASSERT_FALSE(seen.empty()) << list.exercise << ": no case";
    for (char const* seed : some_seeds)
        for (auto const& test : tests_under(seed, list.tests)) {
            std::string const name = test["name"];
            if (list.exempt.count(name))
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

}  // namespace
}  // namespace grader::testing
