// The phong exercise's test program: the student's GLSL functions, pasted into the harness's
// shaders, evaluated on the GPU (GLSL unit tests) and rendered (render tests). Options:
//   --shaders=DIR   the folder holding the student's phong.glsl
// The pseudo-test compile_shaders builds every program and reports the compiler's messages
// and the context (the build stage asks for it before the tests).
#include "probe.hpp"

#include "cases/phong_cases.hpp"
#include "gl/framebuffer.hpp"
#include "gl/headless_context.hpp"
#include "gl/scene_renderer.hpp"
#include "gl/shader_program.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <map>
#include <memory>
#include <stdexcept>

namespace grader::probe {

using namespace cases::phong;

namespace {

std::vector<std::string> const student_files = {"phong.glsl"};

struct Gpu {
    std::unique_ptr<HeadlessContext> context;
    GLuint vertex_array = 0;
    ProgramBuild unit_test, render;
};

ShaderSource shader(const std::string& name)
{
    return assemble_shader(name, GRADER_HARNESS_SHADERS, option("shaders", GRADER_EXERCISE_SHADERS), student_files);
}

Gpu& gpu()
{
    static std::unique_ptr<Gpu> const instance = [] {
        auto g = std::make_unique<Gpu>();
        g->context = HeadlessContext::create();
        GL& gl = g->context->gl;
        gl.GenVertexArrays(1, &g->vertex_array);
        gl.BindVertexArray(g->vertex_array);
        g->unit_test = build_program(gl, shader("unit_test.vert"), shader("phong_unit_test.frag"));
        g->render = build_program(gl, shader("render.vert"), shader("render.frag"));
        return g;
    }();
    return *instance;
}

GLuint program_or_throw(const ProgramBuild& build)
{
    if (!build.program)
        throw std::runtime_error("the shaders do not compile:\n" + build.log);
    return build.program;
}

struct Uniforms {
    GL& gl;
    GLuint program;
    GLint at(const char* name) { return gl.GetUniformLocation(program, name); }
    void set(const char* name, int v) { gl.Uniform1i(at(name), v); }
    void set(const char* name, float v) { gl.Uniform1f(at(name), v); }
    void set(const char* name, glm::vec3 v) { gl.Uniform3fv(at(name), 1, glm::value_ptr(v)); }
};

json run_unit_test(const UnitTest& test, ObservationWriter& out)
{
    Gpu& g = gpu();
    GL& gl = g.context->gl;
    Uniforms u{gl, program_or_throw(g.unit_test)};
    Framebuffer target(gl, int(test.cases.size()), 1, Framebuffer::Format::rgba32f);
    target.bind();
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(u.program);
    gl.BindVertexArray(g.vertex_array);
    u.set("function", int(test.function));
    for (int k = 0; k < int(test.cases.size()); ++k) {
        Case const& c = test.cases[k];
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
        gl.Viewport(k, 0, 1, 1);  // this case's fragment
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
    }
    std::vector<float> const pixels = target.read_rgba32f();
    for (int k = 0; k < int(test.cases.size()); ++k) {
        float const* p = &pixels[std::size_t(k) * 4];
        if (test.function == Function::attenuation)
            out.value(k, encode(p[0]));
        else
            out.value(k, encode(glm::vec3(p[0], p[1], p[2])));
    }
    return nullptr;
}

json compile_report()
{
    json messages = json::array();
    Gpu& g = gpu();
    for (ProgramBuild const* build : {&g.unit_test, &g.render})
        for (ShaderMessage const& m : build->messages)
            messages.push_back({{"file", m.file}, {"line", m.line}, {"column", m.column}, {"severity", m.severity},
                                {"message", m.message}});
    return {{"compiled", g.unit_test.program != 0 && g.render.program != 0},
            {"messages", messages},
            {"log", g.unit_test.log + g.render.log},
            {"backend", g.context->backend()},
            {"renderer", g.context->renderer()},
            {"version", g.context->version()}};
}

}  // namespace

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "compile_shaders") {
        out.value(0, compile_report());
        return;
    }
    for (UnitTest const& test : unit_tests())
        if (test.name == name) {
            run_unit_test(test, out);
            return;
        }
    for (RenderTest const& test : render_tests())
        if (test.name == name) {
            Gpu& g = gpu();
            out.value(0, encode(render_scene(g.context->gl, program_or_throw(g.render), test.scene)));
            return;
        }
    throw std::out_of_range("no test named " + name);
}

std::vector<std::string> all_tests() { return test_names(); }

}  // namespace grader::probe
