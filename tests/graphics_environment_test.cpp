// The untimed GL programs run llvmpipe in vectors of 4 floats (graphics_environment(): less code
// for LLVM to generate), where its default here is 8. The values and the pixels must be the same,
// bit for bit: the reference's programs, every untimed test of every exercise that draws, under
// both widths. Their libraries' writable pages are faulted in at once as they load
// (faulting_in_libraries, run/libraries_faulted_in.cpp): the same values, some 2,000 page faults
// fewer, confined or not.
#include "catalog/catalog.hpp"
#include "rubric/rubric.hpp"
#include "run/run_test_program.hpp"
#include "run/sandbox.hpp"
#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>
#include <linux/perf_event.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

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

// The page faults (the processor's exceptions) of this process's children started while it counts:
// the pages a madvise fills in are counted by getrusage as faults too, not by this event.
class PageFaults {
public:
    PageFaults()
    {
        perf_event_attr attributes{};
        attributes.type = PERF_TYPE_SOFTWARE;
        attributes.size = sizeof attributes;
        attributes.config = PERF_COUNT_SW_PAGE_FAULTS;
        attributes.inherit = 1;
        attributes.exclude_kernel = 1;
        attributes.exclude_hv = 1;
        fd_ = int(syscall(SYS_perf_event_open, &attributes, 0, -1, -1, 0));
    }
    ~PageFaults()
    {
        if (fd_ >= 0)
            close(fd_);
    }
    bool counting() const { return fd_ >= 0; }
    long long count() const
    {
        long long n = -1;
        return read(fd_, &n, sizeof n) == ssize_t(sizeof n) ? n : -1;
    }

private:
    int fd_ = -1;
};

TEST(GraphicsEnvironment, AGLProgramsLibrariesAreFaultedInAsTheyLoad)
{
    fs::path const audit = testing::toolchain().loader_audit;
    ASSERT_FALSE(audit.empty()) << "toolchain.json names no loader_audit, or it was not built";
    std::vector<std::string> const plain = graphics_environment();
    std::vector<std::string> const untimed = faulting_in_libraries(plain, audit);
    EXPECT_NE(std::find(untimed.begin(), untimed.end(), "LD_AUDIT=" + audit.string()), untimed.end());
    EXPECT_EQ(faulting_in_libraries(plain, {}), plain);
    std::vector<std::string> const timed = timed_graphics_environment(untimed);
    EXPECT_TRUE(std::none_of(timed.begin(), timed.end(), [](const std::string& v) { return v.rfind("LD_AUDIT=", 0) == 0; }))
        << "a timed program loads as it would by default";

    // phong's reference, its untimed tests: with the module and without
    ExerciseToolchain const& tools = testing::toolchain().exercises.at("phong");
    Rubric const rubric = load_rubric(testing::repository() / "grader.json");
    RubricExercise const* phong = nullptr;
    for (RubricExercise const& e : rubric.exercises)
        if (e.name == "phong")
            phong = &e;
    ASSERT_NE(phong, nullptr);
    std::vector<std::string> tests;
    for (RubricTest const& test : phong->tests)
        if (!test.timed)
            tests.push_back(test.name);
    RunOptions options;
    options.arguments = {"--shaders=" + tools.reference_shaders.string()};
    options.view.scratch = testing::fresh_folder("faulted-in");
    std::string values[2];
    long long faults[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        options.environment = k == 0 ? untimed : plain;
        PageFaults const counter;
        ASSERT_TRUE(counter.counting()) << "perf_event_open: " << std::strerror(errno);
        ProgramRun const run = run_test_program(tools.reference_program, tests, phong->limits, options);
        faults[k] = counter.count();
        EXPECT_EQ(run.output.find("audit"), std::string::npos) << run.output;
        std::map<std::string, std::map<int, nlohmann::json>> seen;
        for (std::string const& test : tests) {
            ASSERT_TRUE(run.tests.count(test)) << test << "\n" << run.output;
            ASSERT_EQ(run.tests.at(test).outcome, TestRun::Outcome::completed) << test << ": " << run.tests.at(test).reason;
            seen[test] = run.tests.at(test).observations.values;
        }
        values[k] = nlohmann::json(seen).dump();
    }
    EXPECT_EQ(values[0], values[1]) << "every value and pixel the same, bit for bit";
    EXPECT_LT(faults[0] + 1000, faults[1]) << "with the module " << faults[0] << " page faults, without " << faults[1]
                                           << ": libLLVM's 2,100 pages of relocations are faulted in one call";
    fs::remove_all(options.view.scratch);
}

TEST(GraphicsEnvironment, AConfinedGLProgramLoadsTheModuleToo)
{
    GRADER_NEEDS_SANDBOX();
    // the same grading, the module named in toolchain.json and not: the confined program sees it
    fs::path const without = testing::fresh_folder("no-audit") / "toolchain.json";
    {
        std::ifstream in(testing::toolchain().build_directory / "toolchain.json");
        nlohmann::json toolchain = nlohmann::json::parse(in);
        toolchain.erase("loader_audit");
        std::ofstream(without) << toolchain.dump(1);
    }
    long long faults[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        PageFaults const counter;
        ASSERT_TRUE(counter.counting()) << "perf_event_open: " << std::strerror(errno);
        testing::GraderRun const run = testing::run_grader(
            {"grade", "--source", (testing::repository() / "solutions").string(), "--exercise", "phong", "--sandbox", "on"},
            k == 0 ? std::vector<std::string>{} : std::vector<std::string>{"GRADER_TOOLCHAIN=" + without.string()});
        faults[k] = counter.count();
        ASSERT_EQ(run.exit_code, 0) << run.output;
        EXPECT_EQ(run.report.at("score"), run.report.at("max_score")) << run.output;
        EXPECT_EQ(run.output.find("audit"), std::string::npos) << run.output;
        EXPECT_NE(run.report.at("isolation").get<std::string>().find("bubblewrap"), std::string::npos)
            << run.report.at("isolation");
    }
    EXPECT_LT(faults[0] + 1000, faults[1]) << "with the module " << faults[0] << " page faults, without " << faults[1];
    fs::remove_all(without.parent_path());
}

}  // namespace
}  // namespace grader
