// The phong exercise's test program: the student's GLSL functions, pasted into the harness's
// shaders, evaluated on the GPU (GLSL unit tests) and rendered (render tests). Options:
//   --shaders=DIR   the folder holding the student's phong.glsl
// The pseudo-test compile_shaders builds every program and reports the compiler's messages
// and the context (the build stage asks for it before the tests).
#include "probe.hpp"

#include "cases/phong_cases.hpp"
#include "gl/scene_renderer.hpp"
#include "gl/uniforms.hpp"
#include "gpu_programs.hpp"

#include <glm/gtc/type_ptr.hpp>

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

}  // namespace

void run_test(const std::string& name, ObservationWriter& out)
{
    auto const render = [](const RenderTest& test) {
        GpuPrograms& g = gpu();
        return encode(render_scene(g.gl(), g.program("render"), test.scene));
    };
    if (run_gpu_test(name, out, gpu, render_tests(), render))
        return;
    for (UnitTest const& test : unit_tests())
        if (test.name == name) {
            run_unit_test(test, out);
            return;
        }
    throw std::out_of_range("no test named " + name);
}

std::vector<std::string> all_tests() { return test_names(); }

}  // namespace grader::probe
