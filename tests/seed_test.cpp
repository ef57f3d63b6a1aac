// Inputs drawn per student (cases/seed.hpp): the drawn cases differ from seed to seed and are
// the same in the grader and the test program; the solutions keep full marks under any seed (the
// reference is run again on the drawn cases); answers hard-coded for the public cases pass those
// and fail a student's own; batch draws for each student.
#include "support/grader_fixture.hpp"

#include "cases/barycentric_cases.hpp"
#include "cases/seed.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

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
        if (k < 5)
            EXPECT_EQ(alice[k].p, public_cases[k].p) << "the fixed cases stay";
        else {
            EXPECT_NE(alice[k].p, public_cases[k].p) << k;
            EXPECT_NE(alice[k].p, bob[k].p) << k;
            EXPECT_EQ(alice[k].label, "drawn for you");
        }
    }
    EXPECT_EQ(cases::seed_of(""), 0u);
}

TEST(Seeds, SolutionsKeepFullMarksUnderAnySeed)
{
    for (std::string const seed : {"alice", "bob@example.org"}) {
        GraderRun const run = grade(repository() / "solutions", {"barycentric", "matrices"}, {"--seed", seed});
        ASSERT_EQ(run.exit_code, 0) << run.output;
        EXPECT_EQ(run.report["score"], run.report["max_score"]) << seed << "\n" << run.output;
        EXPECT_EQ(run.report["seed"], seed);
    }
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
    EXPECT_NE(inside["output"].get<std::string>().find("drawn for you"), std::string::npos) << inside["output"];
    EXPECT_EQ(inside["output"].get<std::string>().find("(inside)"), std::string::npos)
        << "the fixed cases still pass:\n" << inside["output"];
    fs::remove_all(folder);
}

}  // namespace
}  // namespace grader::testing
