// What the test programs of GLSL exercises share: one headless context per process, the
// exercise's programs built once from the harness's shaders and the student's files (option
// --shaders=DIR), and the report of the pseudo-test compile_shaders.
#pragma once

#include "gl/headless_context.hpp"
#include "gl/shader_program.hpp"
#include "observation/observation_stream.hpp"
#include "scenes/mesh_view.hpp"
#include "observation/codec.hpp"

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace grader::probe {

struct ProgramFiles {
    std::string name, vertex, fragment;  // files of shaders/
};

struct GpuPrograms {
    std::unique_ptr<HeadlessContext> context;
    GLuint vertex_array = 0;
    std::map<std::string, ProgramBuild> programs;
    GL& gl() { return context->gl; }
    GLuint program(const std::string& name) const;  // throws with the compiler's log when it did not build
};

// Made on first use (the context, then every program); throws when there is no context. With
// --compare-shaders=DIR, each program is built a second time from DIR's files, as NAME@compare
// (the reference's, for timings interleaved in one process).
GpuPrograms& gpu_programs(const std::vector<ProgramFiles>& programs, const std::vector<std::string>& student_files);

// The compile_shaders pseudo-test's value: compiled, messages, log, backend, renderer, version.
json compile_report(const GpuPrograms& gpu);

// A GLSL unit test: `program` drawn once per case into its own pixel of a float target, after
// set_case(k) set the case's uniforms; the pixels, one per case.
std::vector<glm::vec4> evaluate_cases(GpuPrograms& gpu, GLuint program, int case_count,
                                      const std::function<void(int)>& set_case);

// The tests every test program that renders has: the pseudo-test compile_shaders, and the render
// tests (each written as one value by render). False when `name` is neither. gpu is called only
// for those, so the numeric tests never make a context.
template <class RenderTest, class Gpu, class Render>
bool run_gpu_test(const std::string& name, ObservationWriter& out, Gpu gpu, const std::vector<RenderTest>& renders,
                  Render render)
{
    if (name == "compile_shaders") {
        out.value(0, compile_report(gpu()));
        return true;
    }
    for (RenderTest const& test : renders)
        if (test.name == name) {
            out.value(0, render(test));
            return true;
        }
    return false;
}

// A GLSL exercise's test: compile_shaders or a render (run_gpu_test), or one of its unit tests,
// which run_unit(test, out) evaluates; throws std::out_of_range for a name it does not have.
template <class UnitTest, class RenderTest, class Gpu, class RunUnit, class Render>
void run_glsl_test(const std::string& name, ObservationWriter& out, Gpu gpu, const std::vector<UnitTest>& units,
                   RunUnit run_unit, const std::vector<RenderTest>& renders, Render render)
{
    if (run_gpu_test(name, out, gpu, renders, render))
        return;
    for (UnitTest const& test : units)
        if (test.name == name)
            return run_unit(test, out);
    throw std::out_of_range("no test named " + name);
}

// The view of a render test, at the size --render-size=N asks for (bench/scene_size), if any.
MeshView sized(MeshView view);

// A render's value: the image, or {"unrenderable": why} when the student's mesh cannot be drawn
// (a wrong value, judged as such, not an error of the test program).
json rendered(const std::function<Image()>& render);

}  // namespace grader::probe
