// Is each render test's image no larger than the comparison needs? For sizes from 16 to 64
// pixels, render every render test with the reference shaders, with the reference on Mesa's
// softpipe (a correct render that differs), and with the known-wrong variants of the calibration
// (tests/calibration_test.cpp); score each against the reference at that size with the rubric's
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

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace grader;

namespace {

struct Variant {
    std::string name;
    std::string find, replace;  // in the exercise's file of solutions/; empty: the reference itself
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
    {"normals",
     {{"reference on softpipe", "", "", true},
      {"inverted winding", "glm::vec3 const n = glm::cross(b - a, c - a);", "glm::vec3 const n = glm::cross(c - a, b - a);"}}},
    {"uv_grid",
     {{"reference on softpipe", "", "", true},
      {"inverted triangles", "glm::uvec3 const triangle_1 = {idx, idx + 1 + Nv, idx + 1};",
       "glm::uvec3 const triangle_1 = {idx, idx + 1, idx + 1 + Nv};"},
      {"u over Nu, not Nu - 1", "float const u = ku / (Nu - 1.0f);", "float const u = ku / float(Nu);"}}},
    {"tangent_space",
     {{"reference on softpipe", "", "", true},
      {"no handedness", "w = -1.0f;  // a mirrored island", "w = 1.0f;  // a mirrored island"},
      {"B from the wrong cross product", "glm::dot(glm::cross(N, T), B_sum[v]) < 0.0f", "glm::dot(glm::cross(T, N), B_sum[v]) < 0.0f"}}},
};

bool is_glsl(const std::string& exercise) { return exercise == "phong" || exercise == "parallax"; }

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
    for (auto const& [exercise, list] : variants) {
        ExerciseToolchain const& tools = toolchain.exercises.at(exercise);
        std::vector<std::string> tests;
        for (std::string const& name : find_exercise(exercise)->tests)
            if (name.rfind("render_", 0) == 0)
                tests.push_back(name);
        fs::path const file = is_glsl(exercise) ? tools.reference_shaders / (exercise + ".glsl")
                                                : toolchain.repository / "solutions" / (exercise + ".cpp");
        std::string const source = read(file);
        // each variant's test program: the probe with other shaders (GLSL), or built by the grader (C++)
        std::map<std::string, std::pair<fs::path, fs::path>> programs;  // name -> (program, shaders)
        for (Variant const& v : list) {
            if (v.find.empty()) {
                programs[v.name] = {tools.reference_program, tools.reference_shaders};
                continue;
            }
            std::string text = source;
            text.replace(text.find(v.find), v.find.size(), v.replace);
            fs::path const folder = work / "variants" / exercise / std::to_string(programs.size());
            fs::create_directories(folder / "shaders");
            if (is_glsl(exercise)) {
                std::ofstream(folder / "shaders" / (exercise + ".glsl")) << text;
                programs[v.name] = {tools.probe_library, folder / "shaders"};
                continue;
            }
            fs::copy(toolchain.repository / "solutions", folder / "source", fs::copy_options::recursive);
            std::ofstream(folder / "source" / (exercise + ".cpp")) << text;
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
