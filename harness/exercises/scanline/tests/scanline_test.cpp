// scanline's own tests: its seeded test and its cases as data.
#include "support/exercise_tests.hpp"
#include "exercises/scanline/scanline_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::scanline::tests(), "table_basic").cases, [](auto const& c) {
        auto const& t = c.triangles.front();
        return fmt::format("p0 == {} && p1 == {} && p2 == {}", cpp(t.v0.pixel), cpp(t.v1.pixel), cpp(t.v2.pixel));
    });
}

INSTANTIATE_TEST_SUITE_P(scanline, SeededTest,
                         ::testing::Values(Seeded{.exercise = "scanline",
                                                  .test = "table_basic",
                                                  .function = "std::vector<Span> scanline_table(",
                                                  .stub_answer = "{}",
                                                  .drawn = 2,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

INSTANTIATE_TEST_SUITE_P(scanline, PublicCases,
                         ::testing::Values(CaseList{.exercise = "scanline",
                                                    .tests = [] { return nlohmann::json(cases::scanline::tests()); },
                                                    .canvas = {cases::scanline::canvas_width, cases::scanline::canvas_height}}));

}  // namespace
}  // namespace grader::testing
