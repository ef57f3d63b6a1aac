// The untimed GL programs run llvmpipe in vectors of 4 floats (graphics_environment(): less code
// for LLVM to generate), where its default here is 8. The values and the pixels must be the same,
// bit for bit: the reference's programs, every untimed test of every exercise that draws, under
// both widths. Their libraries' writable pages are faulted in at once as they load
// (faulting_in_libraries, run/libraries_faulted_in.cpp): the same values, some 2,000 page faults
// fewer, confined or not.
#include "catalog/catalog.hpp"
#include "process/process.hpp"
#include "rubric/rubric.hpp"
#include "run/run_test_program.hpp"
#include "run/sandbox.hpp"
#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>
#include <link.h>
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
    set_variable(environment, "LP_NATIVE_VECTOR_WIDTH", bits);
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

// A library the loader maps well whose program headers lie, in its file, where its mapping has a
// gap (its first segment ends before them): the module reads them from the file, and the program
// runs as without it (red team 44: read where they were mapped, they crashed it).
TEST(GraphicsEnvironment, TheModuleReadsALibrarysHeadersFromItsFile)
{
    fs::path const audit = testing::toolchain().loader_audit;
    ASSERT_FALSE(audit.empty());
    fs::path const folder = testing::fresh_folder("odd-library");
    testing::write_file(folder / "lib.cpp", "extern \"C\" { int data[16] = {1, 2, 3}; int f() { return data[1]; } }\n");
    testing::write_file(folder / "main.cpp",
                        "#include <dlfcn.h>\n#include <cstdio>\nint main(int, char** argv) {\n"
                        "    void* library = dlopen(argv[1], RTLD_NOW);\n    if (!library) return 1;\n"
                        "    auto f = reinterpret_cast<int (*)()>(dlsym(library, \"f\"));\n"
                        "    std::printf(\"f()=%d\\n\", f());\n    return 0;\n}\n");
    std::string const compiler = testing::toolchain().compiler.string();
    auto const run = [&](const std::string& script, const std::vector<std::string>& environment = {}) {
        SpawnOptions options;
        options.argv = {"/bin/sh", "-c", "cd '" + folder.string() + "' && " + script};
        options.environment = minimal_environment();
        options.environment.insert(options.environment.end(), environment.begin(), environment.end());
        return run_command(options, 60, 1 << 16);
    };
    CommandResult const built = run(compiler + " -shared -fPIC -O2 -Wl,-z,max-page-size=0x200000 lib.cpp -o lib.so && " +
                                    compiler + " -O2 main.cpp -o main -ldl");
    ASSERT_TRUE(built.succeeded()) << built.output;
    // the program headers copied to offset 4096, inside the gap after the first segment
    std::string library = testing::read_file(folder / "lib.so");
    ElfW(Ehdr) header{};
    ASSERT_GT(library.size(), 8192u);
    std::memcpy(&header, library.data(), sizeof header);
    ElfW(Phdr) first{};
    std::memcpy(&first, library.data() + header.e_phoff, sizeof first);
    ASSERT_EQ(first.p_type, unsigned(PT_LOAD));
    ASSERT_LT(first.p_filesz, 4096u) << "the first segment ends in its first page";
    std::size_t const table = std::size_t(header.e_phnum) * header.e_phentsize;
    ASSERT_EQ(library.substr(4096, table), std::string(table, '\0')) << "the linker left zeros there";
    library.replace(4096, table, library.substr(header.e_phoff, table));
    header.e_phoff = 4096;
    std::memcpy(library.data(), &header, sizeof header);
    testing::write_file(folder / "odd.so", library);

    CommandResult const plain = run("./main ./odd.so");
    ASSERT_TRUE(plain.succeeded()) << plain.output;
    CommandResult const audited = run("./main ./odd.so", {"LD_AUDIT=" + audit.string()});
    EXPECT_TRUE(audited.succeeded()) << audited.output;
    EXPECT_EQ(audited.output, plain.output);
    fs::remove_all(folder);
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
