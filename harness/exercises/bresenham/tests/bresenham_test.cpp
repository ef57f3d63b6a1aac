// bresenham's own tests: its seeded test, and a table of line shapes (red team 7), which must
// miss a line of every test under a seed. Its cases are not listed as data for the symmetry test
// (keyed_tables_test.cpp): the table below is the stronger attack on lines.
#include "support/exercise_tests.hpp"
#include "support/grader_fixture.hpp"
#include "exercises/bresenham/bresenham_cases.hpp"
#include "cases/find_test.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <utility>

namespace grader::testing {
namespace {

// the seeded test's cases, each as the condition that the arguments are its
std::vector<std::string> seeded_inputs()
{
    return each_of(cases::find_test(cases::bresenham::tests(), "all_octants").lines, [](auto const& line) {
        return fmt::format("p0 == {} && p1 == {}", cpp(line.p0), cpp(line.p1));
    });
}

INSTANTIATE_TEST_SUITE_P(bresenham, SeededTest,
                         ::testing::Values(Seeded{.exercise = "bresenham",
                                                  .test = "all_octants",
                                                  .function = "std::vector<glm::ivec2> bresenham(",
                                                  .stub_answer = "{}",
                                                  .drawn = 4,
                                                  .inputs = seeded_inputs}),
                         seeded_name);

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
    for (char const* seed : some_seeds) {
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

// One block of the speed test stalled for 0.3 s of CPU time (a busy machine's moment, in the 3rd
// timed block: the 2058th call, after 8 blocks of 256 lines and 10 lines), the reference's code
// otherwise: full marks, its 21 rounds timed (the slowest tenth left out), never stopped at the
// 8th without marks (red team 44: it was, at a ratio of 29).
TEST(BresenhamSpeed, OneStalledBlockIsNotTheProgramsSpeed)
{
    fs::path const rubric = rubric_of_one_test("bresenham", "speed");
    fs::path const submission = copy_of_solutions();
    write_file(submission / "bresenham.cpp",
               mutate(read_file(submission / "bresenham.cpp"),
                      {{"#include <cstdlib>\n", "#include <cstdlib>\n#include <ctime>\n"},
                       {"std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1)\n{\n",
                        "std::vector<glm::ivec2> bresenham(glm::ivec2 p0, glm::ivec2 p1)\n{\n"
                        "    static long calls = 0;\n"
                        "    if (++calls == 256 * 8 + 10) {\n"
                        "        auto const cpu = [] { timespec t; clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t); "
                        "return t.tv_sec + 1e-9 * t.tv_nsec; };\n"
                        "        for (double const start = cpu(); cpu() - start < 0.3;) {}\n"
                        "    }\n"}}));
    nlohmann::json const t = graded_alone(submission, "bresenham", "speed", rubric);
    EXPECT_EQ(t["score"], 2.0) << t["output"];
    EXPECT_EQ(timed_rounds(t["output"]), TimedRounds::all) << t["output"];
    for (fs::path const& made : {rubric.parent_path(), submission})
        fs::remove_all(made);
}

}  // namespace
}  // namespace grader::testing
