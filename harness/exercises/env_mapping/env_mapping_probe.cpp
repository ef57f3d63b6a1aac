// The env_mapping exercise's test program: the student's GLSL functions, pasted into the
// exercise's shaders (shaders/ beside this file), evaluated on the GPU (GLSL unit tests) and
// rendered in the harness's cube map (render tests). Options:
//   --shaders=DIR   the folder holding the student's env_mapping.glsl
#include "probes/probe.hpp"

#include "env_mapping_environment.hpp"
#include "exercises/env_mapping/env_mapping_cases.hpp"
#include "gl/framebuffer.hpp"
#include "gl/uniforms.hpp"
#include "probes/gpu_programs.hpp"
#include "scenes/meshes.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace grader::probe {

using namespace cases::env_mapping;

namespace {

std::vector<std::string> const student_files = {"env_mapping.glsl"};
std::string const own = GRADER_EXERCISE_SHADERS_OF_ITS_OWN;  // this exercise's shaders/, in the build's public files

GpuPrograms& gpu()
{
    return gpu_programs({{"unit_test", "unit_test.vert", own + "/env_mapping_unit_test.frag"},
                         {"skybox", "unit_test.vert", own + "/env_mapping_skybox.frag"},
                         {"background", "unit_test.vert", own + "/env_mapping_background.frag"},
                         {"sphere", own + "/env_mapping_sphere.vert", own + "/env_mapping_sphere.frag"}},
                        student_files);
}

void run_unit_test(const UnitTest& test, ObservationWriter& out)
{
    GpuPrograms& g = gpu();
    Uniforms u{g.gl(), g.program("unit_test")};
    std::vector<glm::vec4> const results = evaluate_cases(g, u.program, int(test.cases.size()), [&](int k) {
        Case const& c = test.cases[k];
        u.set("function", int(test.function));
        u.set("arg_I", c.I);
        u.set("arg_N", c.N);
        u.set("arg_eta", c.eta);
        u.set("arg_ndc", c.ndc);
        u.set("arg_inverse_view_projection", c.inverse_view_projection);
    });
    for (int k = 0; k < int(results.size()); ++k)
        out.value(k, encode(glm::vec3(results[k])));
}

GLuint environment_map(GL& gl)
{
    static GLuint const texture = env_mapping::upload_environment(gl, 128);
    return texture;
}

// The background (the student's skybox, or the harness's), then the sphere if the scene has one.
Image render(const RenderTest& test)
{
    GpuPrograms& g = gpu();
    GL& gl = g.gl();
    Framebuffer target(gl, test.width, test.height, Framebuffer::Format::rgba8);
    target.bind();
    gl.ClearColor(0, 0, 0, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, environment_map(gl));
    float const aspect = float(test.width) / float(test.height);

    gl.Disable(GL_DEPTH_TEST);  // the skybox first, writing no depth (the notes' order)
    Uniforms sky{gl, g.program(test.scene == Scene::skybox ? "skybox" : "background")};
    gl.UseProgram(sky.program);
    sky.set("environment", 0);
    sky.set("inverse_view_projection", inverse_view_projection(test.eye, test.target, test.field_of_view, aspect));
    sky.set("target_size", glm::vec2(test.width, test.height));
    gl.BindVertexArray(g.vertex_array);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);

    if (test.scene != Scene::skybox) {
        gl.Enable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_LESS);
        Uniforms sphere{gl, g.program("sphere")};
        gl.UseProgram(sphere.program);
        sphere.set("environment", 0);
        sphere.set("view", glm::lookAt(test.eye, test.target, glm::vec3(0, 1, 0)));
        sphere.set("projection", glm::perspective(glm::radians(test.field_of_view), aspect, 0.1f, 100.0f));
        sphere.set("eye", test.eye);
        sphere.set("glass", test.scene == Scene::glass_sphere ? 1 : 0);
        sphere.set("eta", test.eta);
        std::vector<SceneVertex> const vertices = sphere_mesh(48, 24);
        GLuint buffer = 0, vertex_array = 0;
        gl.GenVertexArrays(1, &vertex_array);
        gl.BindVertexArray(vertex_array);
        gl.GenBuffers(1, &buffer);
        gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(SceneVertex)), vertices.data(), GL_STATIC_DRAW);
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(SceneVertex), nullptr);
        gl.EnableVertexAttribArray(1);
        gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(SceneVertex),
                               reinterpret_cast<const void*>(offsetof(SceneVertex, normal)));
        gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));
        gl.DeleteBuffers(1, &buffer);
        gl.BindVertexArray(g.vertex_array);
        gl.DeleteVertexArrays(1, &vertex_array);
    }
    return Image{test.width, test.height, target.read_rgba8()};
}

// For `grader chart`: the student's reflected and refracted directions over the angle of
// incidence, into glass (eta = 1 / 1.5) and out of it (eta = 1.5, totally reflected beyond 41.8
// degrees), on an incident direction not normalised and a normal of length 2; the grader
// compares them with the exact directions in double precision (env_mapping_charts.cpp).
void measure_directions(ObservationWriter& out)
{
    GpuPrograms& g = gpu();
    Uniforms u{g.gl(), g.program("unit_test")};
    struct Call {
        char const* function;
        float eta, degrees;
        glm::vec3 I, N;
    };
    std::vector<Call> calls;
    std::vector<float> degrees;
    for (float d = 0; d < 85; d += 5)
        degrees.push_back(d);
    for (float d : {38.f, 40.f, 41.f, 41.5f, 41.7f, 41.8f, 41.9f, 42.f, 43.f, 85.f, 88.f, 89.f, 89.5f, 89.9f})
        degrees.push_back(d);
    std::sort(degrees.begin(), degrees.end());
    glm::vec3 const N(0, 2, 0);
    for (auto [function, eta] : {std::pair{"reflected", 1.0f}, std::pair{"refracted", 1 / 1.5f}, std::pair{"refracted", 1.5f}})
        for (float d : degrees) {
            float const a = glm::radians(d);
            calls.push_back({function, eta, d, 3.0f * glm::vec3(std::sin(a), -std::cos(a), 0), N});
        }
    std::vector<glm::vec4> const results = evaluate_cases(g, u.program, int(calls.size()), [&](int k) {
        Call const& c = calls[k];
        u.set("function", int(std::string(c.function) == "reflected" ? Function::reflected : Function::refracted));
        u.set("arg_I", c.I);
        u.set("arg_N", c.N);
        u.set("arg_eta", c.eta);
    });
    for (int k = 0; k < int(results.size()); ++k) {
        Call const& c = calls[k];
        out.value(k, {{"function", c.function}, {"eta", c.eta}, {"degrees", c.degrees}, {"I", encode(c.I)},
                      {"N", encode(c.N)}, {"result", encode(glm::vec3(results[k]))}});
    }
}

}  // namespace

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "measure_directions")
        return measure_directions(out);
    auto const rendered = [](RenderTest test) {
        if (int const size = std::atoi(option("render-size", "0").c_str()); size > 0)  // bench/scene_size
            test.width = test.height = size;
        return encode(render(test));
    };
    run_glsl_test(name, out, gpu, unit_tests(), run_unit_test, render_tests(), rendered);
}

std::vector<std::string> all_tests() { return test_names(); }

}  // namespace grader::probe
