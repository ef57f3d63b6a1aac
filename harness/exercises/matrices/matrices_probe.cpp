#include "probes/probe.hpp"

#include "cases/find_test.hpp"
#include "exercises/matrices/matrices_cases.hpp"
#include "gl/framebuffer.hpp"
#include "gl/uniforms.hpp"
#include "probes/gpu_programs.hpp"
#include "matrices.hpp"

#include <cmath>

namespace grader::probe {

using namespace cases::matrices;

namespace {

json call(Function function, Case const& c)
{
    switch (function) {
    case Function::translation: return encode(ex::translation(c.t));
    case Function::scaling: return encode(ex::scaling(c.s));
    case Function::rotation: return encode(ex::rotation(c.axis, c.angle));
    case Function::model_matrix: return encode(ex::model_matrix(c.t, c.R, c.s));
    case Function::perspective: return encode(ex::perspective(c.fov, c.aspect, c.z_near, c.z_far));
    case Function::camera_matrix: return encode(ex::camera_matrix(c.eye, c.target, c.up));
    case Function::view_matrix: return encode(ex::view_matrix(c.m));
    case Function::normal_matrix: return encode(ex::normal_matrix(c.m));
    case Function::to_ndc: return encode(ex::to_ndc(c.m, c.p));
    }
    return nullptr;
}

}  // namespace

// The share of the planes' pixels whose colour depends on which plane is drawn first, with a
// 24-bit depth buffer and this projection: where the depth test cannot tell them apart (they
// z-fight, and flicker as the camera moves). -1 when nothing is drawn.
double rendered_fighting(const glm::mat4& projection)
{
    GpuPrograms& g = gpu_programs({{"planes", "depth_planes.vert", "depth_planes.frag"}}, {});
    GL& gl = g.gl();
    Uniforms u{gl, g.program("planes")};
    Framebuffer target(gl, 128, 128, Framebuffer::Format::rgba8);
    target.bind();
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.UseProgram(u.program);
    gl.BindVertexArray(g.vertex_array);
    u.set("projection", projection);
    std::vector<std::uint8_t> images[2];
    for (int order = 0; order < 2; ++order) {
        target.bind();
        gl.ClearColor(0, 0, 0, 1);
        gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        std::pair<float, glm::vec3> planes[2] = {{0.0f, glm::vec3(1, 0, 0)}, {0.1f, glm::vec3(0, 0, 1)}};
        if (order == 1)
            std::swap(planes[0], planes[1]);
        for (auto const& [offset, color] : planes) {
            u.set("offset", offset);
            u.set("color", color);
            gl.DrawArrays(GL_TRIANGLES, 0, 6);
        }
        images[order] = target.read_rgba8();
    }
    int drawn = 0, ambiguous = 0;
    for (std::size_t p = 0; p < images[0].size(); p += 4) {
        bool const covered = images[0][p] > 128 || images[0][p + 2] > 128;
        drawn += covered;
        ambiguous += covered && images[0][p] != images[1][p];
    }
    return drawn ? double(ambiguous) / drawn : -1;
}

// For `grader chart`: the student's projection for z_near from 1e-5 to 10 (z_far 1000), and the
// z-fighting it gives on rendered pixels.
void measure_depth(ObservationWriter& out)
{
    int k = 0;
    for (double z_near = 1e-5; z_near <= 10.001; z_near *= std::sqrt(10.0)) {
        glm::mat4 const m = ex::perspective(1.0472f, 1.0f, float(z_near), 1000.0f);
        out.value(k++, {{"z_near", z_near}, {"matrix", encode(m)}, {"rendered_fighting", rendered_fighting(m)}});
    }
}

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "measure_depth")
        return measure_depth(out);
    Test const& test = cases::find_test(tests(), name);
    for (int k = 0; k < int(test.cases.size()); ++k)
        out.value(k, call(test.function, test.cases[k]));
}

std::vector<std::string> all_tests() { return cases::test_names(tests()); }

}  // namespace grader::probe
