// The parallax exercise's test program: the student's parallax.glsl pasted into the harness's
// shaders after the height map's declaration; GLSL unit tests over the two-bump height field,
// renders of a brick plane. Options: --shaders=DIR (the folder holding parallax.glsl).
#include "probe.hpp"

#include "cases/parallax_cases.hpp"
#include "gl/framebuffer.hpp"
#include "gl/texture.hpp"
#include "gl/uniforms.hpp"
#include "gpu_programs.hpp"
#include "scenes/height_field.hpp"
#include "scenes/textures.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <stdexcept>

namespace grader::probe {

using namespace cases::parallax;

namespace {

GpuPrograms& gpu()
{
    return gpu_programs({{"unit_test", "unit_test.vert", "parallax_unit_test.frag"},
                         {"render", "parallax_render.vert", "parallax_render.frag"}},
                        {"parallax.glsl"});
}

struct Textures {
    GLuint bumps = 0, brick_height = 0, brick_color = 0;
};

const Textures& textures()
{
    static Textures const t = [] {
        GL& gl = gpu().gl();
        return Textures{upload_height_texture(gl, height_texture_width, height_texture_height,
                                              height_texture(two_bumps, height_texture_width, height_texture_height)),
                        upload_height_texture(gl, 256, 256, brick_height_texture(256)),
                        upload_color_texture(gl, brick_color_texture(256))};
    }();
    return t;
}

void bind(GL& gl, GLuint program, const char* sampler, int unit, GLuint texture)
{
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.Uniform1i(gl.GetUniformLocation(program, sampler), unit);
}

void run_unit_test(const UnitTest& test, ObservationWriter& out)
{
    GpuPrograms& g = gpu();
    Uniforms u{g.gl(), g.program("unit_test")};
    std::vector<glm::vec4> const results = evaluate_cases(g, u.program, int(test.cases.size()), [&](int k) {
        Case const& c = test.cases[k];
        bind(g.gl(), u.program, "height_map", 0, textures().bumps);
        u.set("function", int(test.function));
        u.set("arg_uv", c.uv);
        u.set("arg_V", c.V);
        u.set("arg_height_scale", c.height_scale);
        u.set("arg_steps", c.steps);
    });
    for (int k = 0; k < int(results.size()); ++k)
        out.value(k, encode(glm::vec2(results[k])));
}

Image render(const RenderTest& test)
{
    GpuPrograms& g = gpu();
    GL& gl = g.gl();
    Uniforms u{gl, g.program("render")};
    Framebuffer target(gl, test.width, test.height, Framebuffer::Format::rgba8);
    target.bind();
    gl.Enable(GL_DEPTH_TEST);
    gl.ClearColor(0.1f, 0.1f, 0.12f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.UseProgram(u.program);
    gl.BindVertexArray(g.vertex_array);
    float const a = glm::radians(test.view_degrees);
    glm::vec3 const eye(0, -2.4f * std::sin(a), 2.4f * std::cos(a));
    u.set("view", glm::lookAt(eye, glm::vec3(0, 0.25f * std::sin(a), 0), glm::vec3(0, 0, 1)));
    u.set("projection", glm::perspective(glm::radians(45.0f), float(test.width) / float(test.height), 0.05f, 20.0f));
    u.set("uv_repeat", 2.0f);
    u.set("eye", eye);
    u.set("method", int(test.function));
    u.set("height_scale", test.height_scale);
    u.set("steps", test.steps);
    bind(gl, u.program, "height_map", 0, textures().brick_height);
    bind(gl, u.program, "color_map", 1, textures().brick_color);
    gl.DrawArrays(GL_TRIANGLES, 0, 6);
    return Image{test.width, test.height, target.read_rgba8()};
}

}  // namespace

void run_test(const std::string& name, ObservationWriter& out)
{
    if (run_gpu_test(name, out, gpu, render_tests(), [](const RenderTest& test) { return encode(render(test)); }))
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
