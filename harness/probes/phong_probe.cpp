// The phong exercise's test program: the student's GLSL functions, pasted into the harness's
// shaders, evaluated on the GPU (GLSL unit tests) and rendered (render tests). Options:
//   --shaders=DIR   the folder holding the student's phong.glsl
// The pseudo-test compile_shaders builds every program and reports the compiler's messages
// and the context (the build stage asks for it before the tests).
#include "probe.hpp"

#include "cases/phong_cases.hpp"
#include "gl/framebuffer.hpp"
#include "gl/headless_context.hpp"
#include "gl/shader_program.hpp"
#include "scenes/meshes.hpp"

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
    void set(const char* name, const glm::mat4& m) { gl.UniformMatrix4fv(at(name), 1, GL_FALSE, glm::value_ptr(m)); }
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

struct GpuMesh {
    GLuint buffer = 0;
    int vertex_count = 0;
};

GpuMesh upload(GL& gl, const std::vector<SceneVertex>& vertices)
{
    GpuMesh mesh;
    gl.GenBuffers(1, &mesh.buffer);
    gl.BindBuffer(GL_ARRAY_BUFFER, mesh.buffer);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(SceneVertex)), vertices.data(), GL_STATIC_DRAW);
    for (GLuint attribute = 0; attribute < 4; ++attribute) {
        gl.EnableVertexAttribArray(attribute);
        gl.VertexAttribPointer(attribute, 3, GL_FLOAT, GL_FALSE, sizeof(SceneVertex),
                               reinterpret_cast<void*>(std::uintptr_t(attribute * sizeof(glm::vec3))));
    }
    mesh.vertex_count = int(vertices.size());
    return mesh;
}

Image render(const Scene& scene)
{
    Gpu& g = gpu();
    GL& gl = g.context->gl;
    Uniforms u{gl, program_or_throw(g.render)};
    Framebuffer target(gl, scene.width, scene.height, Framebuffer::Format::rgba8);
    target.bind();
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.ClearColor(scene.background.r, scene.background.g, scene.background.b, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(u.program);
    gl.BindVertexArray(g.vertex_array);

    u.set("model", scene.model);
    u.set("view", scene.view());
    u.set("projection", scene.projection());
    u.set("eye", scene.eye);
    u.set("shading", int(scene.shading));
    u.set("light_count", int(scene.lights.size()));
    for (std::size_t k = 0; k < scene.lights.size() && k < 4; ++k) {
        std::string const index = "[" + std::to_string(k) + "]";
        u.set(("light_position" + index).c_str(), scene.lights[k].position);
        u.set(("light_color" + index).c_str(), scene.lights[k].color);
    }
    u.set("material_albedo", scene.material.albedo);
    u.set("material_ka", scene.material.ka);
    u.set("material_kd", scene.material.kd);
    u.set("material_ks", scene.material.ks);
    u.set("material_shininess", scene.material.shininess);
    u.set("attenuation_distance", scene.attenuation_distance);
    u.set("fog_distance", scene.fog_distance);
    u.set("fog_color", scene.fog_color);
    u.set("toon_levels", scene.toon_levels);

    std::vector<SceneVertex> const vertices = scene.mesh == MeshKind::sphere
                                                  ? sphere_mesh(scene.mesh_resolution, scene.mesh_resolution / 2)
                                                  : plane_mesh(scene.mesh_resolution);
    GpuMesh const mesh = upload(gl, vertices);
    gl.DrawArrays(GL_TRIANGLES, 0, mesh.vertex_count);
    Image image{scene.width, scene.height, target.read_rgba8()};
    gl.DeleteBuffers(1, &mesh.buffer);
    return image;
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
            out.value(0, encode(render(test.scene)));
            return;
        }
    throw std::out_of_range("no test named " + name);
}

std::vector<std::string> all_tests() { return test_names(); }

}  // namespace grader::probe
