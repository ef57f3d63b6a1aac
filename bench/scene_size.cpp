// Is each GLSL render test's image no larger than the comparison needs? For sizes from 16 to 64
// pixels, render every render test with the reference shaders, with the reference on Mesa's
// softpipe (a correct render that differs), and with the known-wrong variants of the calibration
// (tests/calibration_test.cpp); score each against the reference at that size with the rubric's
// default metric. The smallest size where the correct ones keep full marks and every variant
// that loses points at 64 still loses them is what the test needs. Usage: scene_size
#include "cases/find_test.hpp"
#include "cases/parallax_cases.hpp"
#include "cases/phong_cases.hpp"
#include "images/compare_images.hpp"
#include "observation/codec.hpp"
#include "process/process.hpp"
#include "run/run_test_program.hpp"
#include "toolchain/toolchain.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace grader;

namespace {

struct Variant {
    std::string name;
    std::string find, replace;  // in solutions/shaders/EXERCISE.glsl; empty: the reference itself
    bool softpipe = false;
};

std::map<std::string, std::vector<Variant>> const variants = {
    {"phong",
     {{"reference on softpipe", "", "", true},
      {"no clamp on the diffuse term", "max(n_dot_l, 0.0)", "n_dot_l"},
      {"specular times the albedo", "pow(max(dot(u_r, V), 0.0), shininess) * light_color",
       "pow(max(dot(u_r, V), 0.0), shininess) * light_color * albedo"},
      {"reflection with the wrong sign", "vec3 u_r = 2.0 * n_dot_l * N - L;", "vec3 u_r = L - 2.0 * n_dot_l * N;"},
      {"fog blended the wrong way", "return (1.0 - gamma) * color + gamma * fog_color;",
       "return gamma * color + (1.0 - gamma) * fog_color;"},
      {"round in toon", "return floor(color * levels) / levels;", "return round(color * levels) / levels;"}}},
    {"parallax",
     {{"reference on softpipe", "", "", true},
      {"without the division by V.z", "return uv + h * height_scale * V_tangent.xy / max(V_tangent.z, 0.1);",
       "return uv + h * height_scale * V_tangent.xy;"},
      {"with the wrong sign", "return uv + h * height_scale * V_tangent.xy / max(V_tangent.z, 0.1);",
       "return uv - h * height_scale * V_tangent.xy / max(V_tangent.z, 0.1);"},
      {"steep without interpolation", "            return uv + t_hit * top;", "            return uv + t * top;"}}},
};

std::string read(const fs::path& path)
{
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The render tests' images of the exercise's probe with these shaders, at this size.
std::map<std::string, Image> renders(const ExerciseToolchain& tools, const fs::path& shaders, int size, bool softpipe,
                                     const std::vector<std::string>& tests, const fs::path& work)
{
    Limits limits;
    limits.time_s = 60;
    limits.memory_mb = 4096;
    std::vector<std::string> environment = graphics_environment();
    if (softpipe)
        environment.push_back("GALLIUM_DRIVER=softpipe");
    ProgramRun const run = run_test_program(
        tools.probe_library, tests, limits, work,
        RunOptions{{"--shaders=" + shaders.string(), "--render-size=" + std::to_string(size)}, environment});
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
    for (auto const& [exercise, list] : variants) {
        ExerciseToolchain const& tools = toolchain.exercises.at(exercise);
        std::vector<std::string> const tests = exercise == "phong" ? cases::test_names(cases::phong::render_tests())
                                                                   : cases::test_names(cases::parallax::render_tests());
        std::string const source = read(tools.reference_shaders / (exercise + ".glsl"));
        // score[variant][test][size]
        std::map<std::string, std::map<std::string, std::map<int, double>>> score;
        for (int size : sizes) {
            auto const reference = renders(tools, tools.reference_shaders, size, false, tests, work / "run");
            for (Variant const& v : list) {
                fs::path shaders = tools.reference_shaders;
                if (!v.find.empty()) {
                    shaders = work / "variant";
                    fs::create_directories(shaders);
                    std::string text = source;
                    text.replace(text.find(v.find), v.find.size(), v.replace);
                    std::ofstream(shaders / (exercise + ".glsl")) << text;
                }
                auto const images = renders(tools, shaders, size, v.softpipe, tests, work / "run");
                for (std::string const& test : tests)
                    if (images.count(test) && reference.count(test))
                        score[v.name][test][size] = compare_images(images.at(test), reference.at(test), ImageTolerance{}).score;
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
