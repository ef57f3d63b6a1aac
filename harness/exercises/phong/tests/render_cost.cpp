// What the render half of the harness costs, in one process, with the reference shaders:
//   context   creating the headless context, per backend (first and second in the process)
//   programs  building the two programs (GLSL front end; llvmpipe compiles at the first draw)
//   first     each render test's first frame (the driver's JIT compile included)
//   frame     each render test's steady frame, render and read back, median of ROUNDS
//   unit      a GLSL unit test (one fragment per case), steady
// Usage: render_cost [ROUNDS]
#include "exercises/phong/phong_cases.hpp"
#include "gl/framebuffer.hpp"
#include "gl/headless_context.hpp"
#include "gl/scene_renderer.hpp"
#include "gl/shader_program.hpp"
#include "process/process.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

namespace {

using namespace grader;

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

double milliseconds_since(Clock::time_point start) { return 1000 * seconds_since(start); }

}  // namespace

int main(int argc, char** argv)
{
    int const rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 50;
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);

    for (char const* backend : {"egl-surfaceless", "osmesa"}) {
        setenv("GRADER_GL_BACKEND", backend, 1);
        auto start = Clock::now();
        auto first = HeadlessContext::create();
        double const t1 = milliseconds_since(start);
        start = Clock::now();
        auto second = HeadlessContext::create();
        fmt::print("context {:<16} first {:6.1f} ms, second {:6.1f} ms  ({})\n", backend, t1, milliseconds_since(start),
                   first->renderer());
    }
    setenv("GRADER_GL_BACKEND", "egl-surfaceless", 1);
    auto context = HeadlessContext::create();
    GL& gl = context->gl;
    GLuint vertex_array = 0;
    gl.GenVertexArrays(1, &vertex_array);
    gl.BindVertexArray(vertex_array);
    auto const shader = [](const std::string& name) {
        return assemble_shader(name, GRADER_BENCH_SHADERS, GRADER_BENCH_REFERENCE_SHADERS, {"phong.glsl"});
    };
    auto start = Clock::now();
    ProgramBuild const render = build_program(gl, shader("render.vert"), shader("render.frag"));
    ProgramBuild const unit = build_program(gl, shader("unit_test.vert"), shader("phong_unit_test.frag"));
    fmt::print("programs  built in {:.1f} ms\n", milliseconds_since(start));

    fmt::print("{:<20} {:>10} {:>12}\n", "render test", "first ms", "frame ms");
    for (cases::phong::RenderTest const& test : cases::phong::render_tests()) {
        start = Clock::now();
        render_scene(gl, render.program, test.scene);
        double const first = milliseconds_since(start);
        std::vector<double> frames;
        for (int k = 0; k < rounds; ++k) {
            start = Clock::now();
            render_scene(gl, render.program, test.scene);
            frames.push_back(milliseconds_since(start));
        }
        fmt::print("{:<20} {:>10.2f} {:>12.3f}\n", test.name, first, median(frames));
    }

    std::vector<double> units;
    for (int k = 0; k < rounds; ++k) {
        start = Clock::now();
        Framebuffer target(gl, 5, 1, Framebuffer::Format::rgba32f);
        target.bind();
        gl.UseProgram(unit.program);
        for (int c = 0; c < 5; ++c) {
            gl.Viewport(c, 0, 1, 1);
            gl.DrawArrays(GL_TRIANGLES, 0, 3);
        }
        target.read_rgba32f();
        units.push_back(milliseconds_since(start));
    }
    fmt::print("unit test (5 cases)  steady {:.3f} ms\n", median(units));
    return 0;
}
