// The parallax exercise's test program: the student's parallax.glsl pasted into the harness's
// shaders after the height map's declaration; GLSL unit tests over the two-bump height field,
// renders of a brick plane. Options: --shaders=DIR (the folder holding parallax.glsl).
#include "probes/probe.hpp"
#include "observation/timed_protocol.hpp"
#include "observation/timing.hpp"

#include "exercises/parallax/parallax_cases.hpp"
#include "gl/framebuffer.hpp"
#include "gl/texture.hpp"
#include "gl/uniforms.hpp"
#include "probes/gpu_programs.hpp"
#include "scenes/height_field.hpp"
#include "scenes/turned.hpp"
#include "scenes/textures.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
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
                        upload_color_texture(gl, brick_color_texture(256), false)};
    }();
    return t;
}

void bind(GL& gl, GLuint program, const char* sampler, int unit, GLuint texture)
{
    gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
    gl.BindTexture(GL_TEXTURE_2D, texture);
    gl.Uniform1i(gl.GetUniformLocation(program, sampler), unit);
}

std::vector<glm::vec2> evaluate(Function function, const std::vector<Case>& cases)
{
    GpuPrograms& g = gpu();
    Uniforms u{g.gl(), g.program("unit_test")};
    std::vector<glm::vec4> const results = evaluate_cases(g, u.program, int(cases.size()), [&](int k) {
        Case const& c = cases[k];
        bind(g.gl(), u.program, "height_map", 0, textures().bumps);
        u.set("function", int(function));
        u.set("arg_uv", c.uv);
        u.set("arg_V", c.V);
        u.set("arg_height_scale", c.height_scale);
        u.set("arg_steps", c.steps);
    });
    std::vector<glm::vec2> uvs;
    for (glm::vec4 const& r : results)
        uvs.emplace_back(r);
    return uvs;
}

void run_unit_test(const UnitTest& test, ObservationWriter& out)
{
    std::vector<glm::vec2> const uvs = evaluate(test.function, test.cases);
    for (int k = 0; k < int(uvs.size()); ++k)
        out.value(k, encode(uvs[k]));
}

// Where the eye is: `degrees` from the plane's normal, `distance` from the point it looks at, turned
// about the normal by `azimuth`.
struct PlaneView {
    float degrees = 60, azimuth = 0, distance = 2.4f;
    float looked_at_height = 0.25f;  // the point looked at, this much of sin(degrees) towards the eye's side
    float height_scale = 0.08f;
    float aspect = 1;
};

// Draws the brick plane with the method into the bound target.
void draw_plane(GL& gl, GLuint program, Function function, int steps, const PlaneView& view)
{
    Uniforms u{gl, program};
    float const a = glm::radians(view.degrees);
    glm::vec3 const normal(0, 0, 1), origin(0);
    glm::vec3 const eye =
        turned({0, -view.distance * std::sin(a), view.distance * std::cos(a)}, origin, normal, view.azimuth);
    glm::vec3 const looked_at = turned({0, view.looked_at_height * std::sin(a), 0}, origin, normal, view.azimuth);
    gl.UseProgram(program);
    u.set("view", glm::lookAt(eye, looked_at, normal));
    u.set("projection", glm::perspective(glm::radians(45.0f), view.aspect, 0.05f, 20.0f));
    u.set("uv_repeat", 2.0f);
    u.set("eye", eye);
    u.set("method", int(function));
    u.set("height_scale", view.height_scale);
    u.set("steps", steps);
    bind(gl, program, "height_map", 0, textures().brick_height);
    bind(gl, program, "color_map", 1, textures().brick_color);
    gl.ClearColor(0.1f, 0.1f, 0.12f, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.DrawArrays(GL_TRIANGLES, 0, 6);
}

// Binds the target, with the state every draw of the plane needs.
void bind_for_the_plane(GpuPrograms& g, Framebuffer& target)
{
    target.bind();
    g.gl().Enable(GL_DEPTH_TEST);
    g.gl().BindVertexArray(g.vertex_array);
}

Image render(const RenderTest& test)
{
    GpuPrograms& g = gpu();
    Framebuffer target(g.gl(), test.width, test.height, Framebuffer::Format::rgba8);
    bind_for_the_plane(g, target);
    draw_plane(g.gl(), g.program("render"), test.function, test.steps,
               {.degrees = test.view_degrees,
                .azimuth = test.azimuth_degrees,
                .height_scale = test.height_scale,
                .aspect = float(test.width) / float(test.height)});
    return Image{test.width, test.height, target.read_rgba8()};
}

// The median cost of a frame for the student's program and, interleaved with it in this process,
// the reference's (with --compare-shaders): {"yours": TIMING, "reference": TIMING} (observation/timing.hpp).
json frame_milliseconds(Function function, int steps)
{
    GpuPrograms& g = gpu();
    GL& gl = g.gl();
    Framebuffer target(gl, 256, 256, Framebuffer::Format::rgba8);
    bind_for_the_plane(g, target);
    bool const compare = g.programs.count("render@compare") > 0;
    std::vector<std::pair<std::string, GLuint>> programs = {{"yours", g.program("render")}};
    if (compare)
        programs.emplace_back("reference", g.program("render@compare"));
    std::map<std::string, std::vector<double>> times;
    for (int round = 0; round < 16; ++round)
        for (auto const& [who, program] : programs) {
            auto const start = std::chrono::steady_clock::now();
            draw_plane(gl, program, function, steps, {});  // the plane at 60 degrees, 256x256
            gl.Finish();
            if (round > 0)  // the first frame compiles the shaders
                times[who].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
    json result;
    for (auto& [who, t] : times)
        result[who] = timing_json(t);
    return result;
}

// Pseudo-tests for `grader chart`: the methods' answers on the measured fragments, and their
// cost per frame.
void measure_steps(ObservationWriter& out)
{
    int k = 0;
    for (int steps : std::vector<int>{0, 1, 2, 4, 8, 16, 32, 64, 128}) {
        Function const function = steps == 0 ? Function::parallax_uv : Function::steep_parallax_uv;
        json uvs = json::array();
        for (float degrees : {45.0f, 60.0f, 72.0f})
            uvs.push_back(encode(evaluate(function, measurement_cases(degrees, steps))));
        out.value(k++, {{"steps", steps}, {"uv", uvs}, {"frame_ms", frame_milliseconds(function, steps)}});
    }
}

void measure_angles(ObservationWriter& out)
{
    int k = 0;
    for (float degrees : measured_angles)
        out.value(k++, {{"degrees", degrees},
                        {"first_order", encode(evaluate(Function::parallax_uv, measurement_cases(degrees, 0)))},
                        {"steep", encode(evaluate(Function::steep_parallax_uv, measurement_cases(degrees, 32)))}});
}

}  // namespace

// The speed test: each block one frame of the brick plane (speed_frame()), drawn and read back,
// every row sent (the grader checks a sample of them against the reference's). The shaders are
// compiled and the textures made before the first block.
void serve_timed(const std::string& test, timed::Server& server)
{
    if (test != speed_test)
        throw std::runtime_error("parallax has no timed test " + test);
    GpuPrograms& g = gpu();
    std::string const renderer = g.context->renderer();
    if (renderer.find("llvmpipe") == std::string::npos && renderer.find("softpipe") == std::string::npos)
        throw std::runtime_error("the speed test times the frame as the program's CPU time, which holds a software "
                                 "renderer's work and not a GPU's: this one is " + renderer +
                                 " (grade with Mesa's llvmpipe, as the reference images are made)");
    textures();
    Framebuffer target(g.gl(), speed_size, speed_size, Framebuffer::Format::rgba8);
    bind_for_the_plane(g, target);
    timed::Command command;
    std::vector<std::uint8_t> row(std::size_t(4) * speed_size);
    while (server.next(command)) {
        if (command.count != std::uint32_t(speed_size))
            throw std::runtime_error("a block of the parallax speed test is one frame of " + std::to_string(speed_size) + " rows");
        SpeedFrame const frame = speed_frame(command.seed);
        draw_plane(g.gl(), g.program("render"), Function::steep_parallax_uv, speed_steps,
                   {.degrees = speed_view_degrees,
                    .azimuth = frame.azimuth_degrees,
                    .distance = speed_eye_distance,
                    .looked_at_height = 0,
                    .height_scale = frame.height_scale});
        std::vector<std::uint8_t> const pixels = target.read_rgba8();
        for (int y = 0; y < speed_size; ++y) {
            std::copy_n(pixels.begin() + std::ptrdiff_t(row.size()) * y, row.size(), row.begin());
            timed::add_record(server.answer(), row);
        }
        server.send();
    }
}

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "measure_parallax_steps")
        return measure_steps(out);
    if (name == "measure_parallax_angles")
        return measure_angles(out);
    if (name == speed_test)  // timed (serve_timed): nothing to observe outside its blocks
        return;
    auto const render_at_size = [](RenderTest test) {
        if (int const size = std::atoi(option("render-size", "0").c_str()); size > 0)  // bench/scene_size
            test.width = test.height = size;
        return encode(render(test));
    };
    run_glsl_test(name, out, gpu, unit_tests(), run_unit_test, render_tests(), render_at_size);
}

std::vector<std::string> all_tests()
{
    std::vector<std::string> all = test_names();
    all.push_back(speed_test);
    return all;
}

}  // namespace grader::probe
