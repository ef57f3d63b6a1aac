// The tangent_space exercise's test program: the student's C++ (triangle and vertex tangents)
// linked in, the student's normal_map.glsl pasted into the harness's shaders (--shaders=DIR).
#include "probes/probe.hpp"

#include "cases/find_test.hpp"
#include "exercises/tangent_space/tangent_space_cases.hpp"
#include "gl/mesh_renderer.hpp"
#include "gl/texture.hpp"
#include "gl/uniforms.hpp"
#include "probes/gpu_programs.hpp"
#include "scenes/textures.hpp"
#include "tangent_space.hpp"

namespace grader::probe {

using namespace cases::tangent_space;

namespace {

GpuPrograms& gpu()
{
    return gpu_programs({{"unit_test", "unit_test.vert", "normal_map_unit_test.frag"},
                         {"render", "mesh.vert", "normal_mapped.frag"}},
                        {"normal_map.glsl"});
}

ex::Mesh mesh_of(const TangentMesh& m) { return {m.position, m.normal, m.uv, m.connectivity}; }

void normal_from_map(const Test& test, ObservationWriter& out)
{
    GpuPrograms& g = gpu();
    Uniforms u{g.gl(), g.program("unit_test")};
    std::vector<glm::vec4> const results = evaluate_cases(g, u.program, int(test.maps.size()), [&](int k) {
        MapCase const& c = test.maps[k];
        u.set("arg_T", c.T);
        u.set("arg_B", c.B);
        u.set("arg_N", c.N);
        u.set("arg_rgb", c.rgb);
    });
    for (int k = 0; k < int(results.size()); ++k)
        out.value(k, encode(glm::vec3(results[k])));
}

json render(const RenderTest& test)
{
    GpuPrograms& g = gpu();
    static GLuint const color = upload_color_texture(g.gl(), brick_color_texture(64));
    static GLuint const normals = upload_color_texture(g.gl(), brick_normal_texture(64));
    RenderMesh const mesh{test.mesh.position, test.mesh.normal, test.mesh.uv, ex::vertex_tangents(mesh_of(test.mesh)),
                          test.mesh.connectivity};
    return rendered([&] { return render_mesh(g.gl(), g.program("render"), mesh, sized(test.view), color, normals); });
}

}  // namespace

void run_test(const std::string& name, ObservationWriter& out)
{
    if (run_gpu_test(name, out, gpu, render_tests(), render))
        return;
    Test const& test = cases::find_test(tests(), name);
    if (test.function == Function::normal_from_map) {
        normal_from_map(test, out);
        return;
    }
    for (int k = 0; k < test.case_count(); ++k) {
        if (test.function == Function::triangle_tangent) {
            TriangleCase const& c = test.triangles[k];
            auto const frame = ex::triangle_tangent(c.p0, c.p1, c.p2, c.uv0, c.uv1, c.uv2);
            out.value(k, frame ? json{encode(frame->first), encode(frame->second)} : json(nullptr));
        } else {
            out.value(k, encode(ex::vertex_tangents(mesh_of(test.meshes[k]))));
        }
    }
}

std::vector<std::string> all_tests() { return test_names(); }

}  // namespace grader::probe
