// The untimed GL programs run llvmpipe in vectors of 4 floats (graphics_environment(): less code
// for LLVM to generate), where its default here is 8. The values and the pixels must be the same,
// bit for bit: the reference's programs, every untimed test of every exercise that draws, under
// both widths.
#include "catalog/catalog.hpp"
#include "rubric/rubric.hpp"
#include "run/run_test_program.hpp"
#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace grader {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> with_width(std::vector<std::string> environment, const std::string& bits)
{
    environment.erase(std::remove_if(environment.begin(), environment.end(),
                                     [](const std::string& v) { return v.rfind("LP_NATIVE_VECTOR_WIDTH=", 0) == 0; }),
                      environment.end());
    environment.push_back("LP_NATIVE_VECTOR_WIDTH=" + bits);
    return environment;
}

TEST(GraphicsEnvironment, NarrowVectorsDrawTheSamePixelsAsWideOnes)
{
    std::vector<std::string> const untimed = graphics_environment();
    ASSERT_NE(std::find(untimed.begin(), untimed.end(), "LP_NATIVE_VECTOR_WIDTH=128"), untimed.end());
    std::vector<std::string> const timed = timed_graphics_environment(untimed);
    EXPECT_TRUE(std::none_of(timed.begin(), timed.end(),
                             [](const std::string& v) { return v.rfind("LP_NATIVE_VECTOR_WIDTH=", 0) == 0; }))
        << "a timed frame is drawn as wide as the driver makes it";

    Rubric const rubric = load_rubric(testing::repository() / "grader.json");
    int compared = 0;
    for (auto const& [name, tools] : testing::toolchain().exercises) {
        RubricExercise const* exercise = nullptr;
        for (RubricExercise const& e : rubric.exercises)
            if (e.name == name)
                exercise = &e;
        ExerciseSpec const* spec = find_exercise(name);
        if (!exercise || !spec || !spec->renders || tools.reference_program.empty())
            continue;
        std::vector<std::string> tests;
        for (RubricTest const& test : exercise->tests)
            if (!test.timed)
                tests.push_back(test.name);
        RunOptions options;
        if (!spec->shader_files.empty())  // a GLSL exercise, or the GLSL half of a C++ one
            options.arguments = {"--shaders=" + tools.reference_shaders.string()};
        options.view.scratch = testing::fresh_folder("width-" + name);
        std::map<std::string, std::map<int, nlohmann::json>> seen[2];
        int k = 0;
        for (std::string const bits : {"128", "256"}) {
            options.environment = with_width(untimed, bits);
            ProgramRun const run = run_test_program(tools.reference_program, tests, exercise->limits, options);
            for (std::string const& test : tests) {
                ASSERT_TRUE(run.tests.count(test)) << name << "." << test << " at " << bits << " bits\n" << run.output;
                ASSERT_EQ(run.tests.at(test).outcome, TestRun::Outcome::completed)
                    << name << "." << test << " at " << bits << " bits: " << run.tests.at(test).reason;
                seen[k][test] = run.tests.at(test).observations.values;
            }
            ++k;
        }
        for (std::string const& test : tests) {
            std::string const a = nlohmann::json(seen[0][test]).dump(), b = nlohmann::json(seen[1][test]).dump();
            EXPECT_EQ(a, b) << name << "." << test << ": 128 bits against 256";
            ++compared;
        }
        fs::remove_all(options.view.scratch);
    }
    EXPECT_GT(compared, 60) << "the tests of the seven exercises that draw";
}

}  // namespace
}  // namespace grader
