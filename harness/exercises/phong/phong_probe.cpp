// The phong exercise's test program: the student's GLSL functions, pasted into the harness's
// shaders, evaluated on the GPU (GLSL unit tests) and rendered (render tests). Options:
//   --shaders=DIR   the folder holding the student's phong.glsl
// The pseudo-test compile_shaders builds every program and reports the compiler's messages
// and the context (the build stage asks for it before the tests).
#include "probes/probe.hpp"
#include "observation/timing.hpp"

#include "exercises/phong/phong_cases.hpp"
#include "gl/scene_renderer.hpp"
#include "gl/uniforms.hpp"
#include "probes/gpu_programs.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

namespace grader::probe {

using namespace cases::phong;

namespace {

std::vector<std::string> const student_files = {"phong.glsl"};

GpuPrograms& gpu()
{
    return gpu_programs({{"unit_test", "unit_test.vert", "phong_unit_test.frag"}, {"render", "render.vert", "render.frag"}},
                        student_files);
}

void run_unit_test(const UnitTest& test, ObservationWriter& out)
{
    GpuPrograms& g = gpu();
    Uniforms u{g.gl(), g.program("unit_test")};
    std::vector<glm::vec4> const results = evaluate_cases(g, u.program, int(test.cases.size()), [&](int k) {
        Case const& c = test.cases[k];
        u.set("function", int(test.function));
        u.set("arg_N", c.N);
        u.set("arg_L", c.L);
        u.set("arg_V", c.V);
        u.set("arg_light_color", c.light_color);
        u.set("arg_albedo", c.albedo);
        u.set("arg_ka", c.ka);
        u.set("arg_kd", c.kd);
        u.set("arg_ks", c.ks);
        u.set("arg_shininess", c.shininess);
        u.set("arg_distance", c.distance);
        u.set("arg_limit", c.limit);
        u.set("arg_color", c.color);
        u.set("arg_fog_color", c.fog_color);
        u.set("arg_levels", c.levels);
    });
    for (int k = 0; k < int(results.size()); ++k)
        out.value(k, test.function == Function::attenuation ? encode(results[k].x) : encode(glm::vec3(results[k])));
}

// The mean difference of two images, in levels (0-255) per channel.
double mean_difference(const Image& a, const Image& b)
{
    double sum = 0;
    for (std::size_t k = 0; k < a.rgba.size(); ++k)
        if (k % 4 != 3)
            sum += std::abs(int(a.rgba[k]) - int(b.rgba[k]));
    return sum / double(a.rgba.size() / 4 * 3);
}

// For `grader chart`: flat, Gouraud and Phong shading of the sphere over its tessellation, each
// image against the converged one (Phong, 256 slices), and the cost of a frame, the student's
// program and the reference's (--compare-shaders) interleaved.
void measure_shading(ObservationWriter& out)
{
    GpuPrograms& g = gpu();
    bool const compare = g.programs.count("render@compare") > 0;
    Scene base = render_tests()[2].scene;  // the Phong sphere
    base.width = base.height = 128;
    Scene converged = base;
    converged.mesh_resolution = 256;
    Image const truth = render_scene(g.gl(), g.program("render"), converged);
    int k = 0;
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong})
        for (int slices : {4, 6, 8, 12, 16, 24, 32, 48, 64}) {
            Scene scene = base;
            scene.shading = shading;
            scene.mesh_resolution = slices;
            Image const image = render_scene(g.gl(), g.program("render"), scene);
            std::map<std::string, std::vector<double>> times;
            for (int round = 0; round < 7; ++round)
                for (auto [who, program] : {std::pair{"yours", "render"}, std::pair{"reference", "render@compare"}}) {
                    if (!compare && std::string(who) == "reference")
                        continue;
                    auto const start = std::chrono::steady_clock::now();
                    render_scene(g.gl(), g.program(program), scene);
                    times[who].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
                }
            json frame;
            for (auto& [who, t] : times)
                frame[who] = timing_json(t);
            char const* names[] = {"flat", "Gouraud", "Phong"};
            out.value(k++, {{"shading", names[int(shading)]}, {"slices", slices}, {"error", mean_difference(image, truth)},
                            {"frame_ms", frame}});
        }
}

}  // namespace

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "measure_shading")
        return measure_shading(out);
    auto const render = [](const RenderTest& test) {
        GpuPrograms& g = gpu();
        Scene scene = test.scene;
        if (int const size = std::atoi(option("render-size", "0").c_str()); size > 0)  // bench/scene_size
            scene.width = scene.height = size;
        return encode(render_scene(g.gl(), g.program("render"), scene));
    };
    run_glsl_test(name, out, gpu, unit_tests(), run_unit_test, render_tests(), render);
}

std::vector<std::string> all_tests() { return test_names(); }

}  // namespace grader::probe
