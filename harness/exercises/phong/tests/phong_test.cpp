// phong's own tests: its seeded test, its renders' scenes, its cases as data, and a table of
// public answers keyed on ratios and channels (red team 7), which must pass no factor test under
// a seed.
#include "support/exercise_tests.hpp"
#include "support/reference_answers.hpp"
#include "exercises/phong/phong_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <vector>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::phong::unit_tests(), "phong_all_terms").cases, [](auto const& c) {
        return fmt::format("{} && {} && {} && {} && {} && {} && {} && {} && {}", glsl("N", c.N), glsl("L", c.L),
                           glsl("V", c.V), glsl("light_color", c.light_color), glsl("albedo", c.albedo),
                           glsl("ka", c.ka), glsl("kd", c.kd), glsl("ks", c.ks), glsl("shininess", c.shininess));
    });
}

INSTANTIATE_TEST_SUITE_P(phong, SeededTest,
                         ::testing::Values(Seeded{.exercise = "phong",
                                                  .test = "phong_all_terms",
                                                  .function = "vec3 phong(",
                                                  .stub_answer = "vec3(0.0)",
                                                  .drawn = 2,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(phong, PublicCases,
                         ::testing::Values(CaseList{.exercise = "phong",
                                                    .tests = [] { return nlohmann::json(cases::phong::unit_tests()); },
                                                    .ignored = [](const nlohmann::json& test) {
                                                        if (test["function"] == int(cases::phong::Function::phong))  // its distances are no input of it
                                                            return std::set<std::string>{"light_color", "distance", "limit"};
                                                        return std::set<std::string>{"light_color"};
                                                    }}));

using Key = std::vector<float>;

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
    for (char const* seed : some_seeds) {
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
    EXPECT_EQ(tests_seen, 3 * int(std::size(some_seeds)));  // attenuation, fog, toon
}

INSTANTIATE_TEST_SUITE_P(phong, RenderScenes, ::testing::Values(Scenes{"phong", [] {
                             std::vector<std::string> scenes;
                             for (auto const& t : cases::phong::render_tests())
                                 scenes.push_back(show(t.scene.eye) + show(t.scene.lights[0].position) + show(t.scene.model[0]));
                             return scenes;
                         }}));

}  // namespace
}  // namespace grader::testing
