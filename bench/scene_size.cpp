// Is each render test's image no larger than the comparison needs? For sizes from 16 to 64
// pixels, render every render test with the reference shaders, with the reference on Mesa's
// softpipe (a correct render that differs), and with the known-wrong variants of the calibration
// (each exercise's tests/calibration.json, those that must fail a render); score each against the reference at that size with the rubric's
// default metric. The smallest size where the correct ones keep full marks and every variant
// that loses points at 64 still loses them is what the test needs. Usage: scene_size
#include "catalog/catalog.hpp"
#include "images/compare_images.hpp"
#include "rubric/rubric.hpp"
#include "observation/codec.hpp"
#include "process/process.hpp"
#include "run/run_test_program.hpp"
#include "toolchain/toolchain.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace grader;

namespace {

struct Variant {
    std::string name;
    std::vector<std::pair<std::string, std::string>> changes;  // find, replace in `file` of solutions/; none: the reference
    std::string file;                                          // relative to a submission
    bool softpipe = false;
};

// An exercise's variants: the reference on softpipe, and the known-wrong variants of its
// calibration (harness/exercises/NAME/tests/calibration.json) that must fail a render test.
std::vector<Variant> variants_of(const ExerciseSpec& exercise, const fs::path& repository)
{
    std::vector<Variant> found = {{.name = "reference on softpipe", .softpipe = true}};
    std::ifstream in(repository / "harness/exercises" / exercise.name / "tests/calibration.json");
    if (!in)
        return found;
    nlohmann::json const calibration = nlohmann::json::parse(in);
    for (nlohmann::json const& wrong : calibration.value("known_wrong", nlohmann::json::array())) {
        std::vector<std::string> const must_fail = wrong.at("must_fail");
        if (std::none_of(must_fail.begin(), must_fail.end(), [](const std::string& t) { return is_render_test(t); }))
            continue;
        Variant v{.name = wrong.at("name"), .file = wrong.value("file", exercise.source_file())};
        for (nlohmann::json const& change : wrong.at("changes"))
            v.changes.emplace_back(change.at("find"), change.at("replace"));
        found.push_back(v);
    }
    return found;
}

std::string read(const fs::path& path)
{
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The render tests' images of a test program with these shaders, at this size.
std::map<std::string, Image> renders(const fs::path& program, const fs::path& shaders, int size, bool softpipe,
                                     const std::vector<std::string>& tests, const fs::path& work)
{
    Limits limits;
    limits.time_s = 60;
    limits.memory_mb = 4096;
    std::vector<std::string> environment = graphics_environment();
    if (softpipe)
        environment.push_back("GALLIUM_DRIVER=softpipe");
    RunOptions options;
    options.arguments = {"--shaders=" + shaders.string(), "--render-size=" + std::to_string(size)};
    options.environment = environment;
    options.view.scratch = work / "scratch";
    ProgramRun const run = run_test_program(program, tests, limits, options);
    std::map<std::string, Image> images;
    for (std::string const& test : tests) {
        auto const& values = run.tests.at(test).observations.values;
        if (values.count(0))
            images[test] = decode_image(values.at(0));
    }
    return images;
}

}  // namespace

int main()
{
    Toolchain const toolchain = load_toolchain(GRADER_BENCH_TOOLCHAIN);
    fs::path const work = fs::temp_directory_path() / "grader-scene-size";
    fs::remove_all(work);
    fs::create_directories(work / "run");
    std::vector<int> const sizes = {16, 24, 32, 48, 64};
    for (ExerciseSpec const& spec : catalog()) {
        if (!spec.has_render_tests())
            continue;
        std::string const& exercise = spec.name;
        std::vector<Variant> const list = variants_of(spec, toolchain.repository);
        bool const glsl = spec.language == Language::glsl;
        ExerciseToolchain const& tools = toolchain.exercises.at(exercise);
        std::vector<std::string> tests;
        for (std::string const& name : spec.tests)
            if (is_render_test(name))
                tests.push_back(name);
        // each variant's test program: the probe with other shaders (GLSL), or built by the grader (C++)
        std::map<std::string, std::pair<fs::path, fs::path>> programs;  // name -> (program, shaders)
        for (Variant const& v : list) {
            if (v.changes.empty()) {
                programs[v.name] = {tools.reference_program, tools.reference_shaders};
                continue;
            }
            fs::path const folder = work / "variants" / exercise / std::to_string(programs.size());
            fs::create_directories(folder);
            fs::copy(toolchain.repository / "solutions", folder / "source", fs::copy_options::recursive);
            std::string text = read(folder / "source" / v.file);
            for (auto const& [find, replace] : v.changes)
                text.replace(text.find(find), find.size(), replace);
            std::ofstream(folder / "source" / v.file) << text;
            if (glsl) {
                programs[v.name] = {tools.probe_library, folder / "source/shaders"};
                continue;
            }
            SpawnOptions options;
            options.argv = {GRADER_BENCH_GRADER, "grade", "--source", (folder / "source").string(), "--exercise", exercise,
                            "--out", "", "--json", "", "--keep-work", (folder / "work").string()};
            options.environment = minimal_environment({"TMPDIR"});
            run_command(options, 300, 1 << 20);
            programs[v.name] = {folder / "work" / exercise / "build" / ("test_" + exercise), folder / "work" / exercise / "shaders"};
        }
        // the rubric's image tolerance of the exercise's render tests
        ImageTolerance const tolerance = load_rubric(toolchain.repository / "grader.json").find(exercise)->tests.back().image;
        // score[variant][test][size]
        std::map<std::string, std::map<std::string, std::map<int, double>>> score;
        for (int size : sizes) {
            auto const reference = renders(tools.reference_program, tools.reference_shaders, size, false, tests, work / "run");
            for (Variant const& v : list) {
                auto const& [program, shaders] = programs.at(v.name);
                auto const images = renders(program, shaders, size, v.softpipe, tests, work / "run");
                for (std::string const& test : tests)
                    if (images.count(test) && reference.count(test))
                        score[v.name][test][size] = compare_images(images.at(test), reference.at(test), tolerance).score;
            }
        }
        fmt::print("{}: score against the reference at each size (16 24 32 48 64); smallest size that separates\n", exercise);
        for (std::string const& test : tests) {
            int smallest = 0;
            for (int size : sizes) {
                bool separates = true;
                for (Variant const& v : list) {
                    double const at_64 = score[v.name][test][64], here = score[v.name][test][size];
                    if (v.softpipe)
                        separates = separates && here == 1;
                    else if (at_64 < 1)
                        separates = separates && here < 1;
                }
                if (separates && !smallest)
                    smallest = size;
            }
            fmt::print("  {:<20} needs {:>2} px (it uses 64)\n", test, smallest);
            for (Variant const& v : list) {
                std::string row;
                for (int size : sizes)
                    row += fmt::format(" {:4.2f}", score[v.name][test][size]);
                fmt::print("      {:<34}{}\n", v.name, row);
            }
        }
    }
    fs::remove_all(work);
    return 0;
}
