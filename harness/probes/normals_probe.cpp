#include "probe.hpp"

#include "cases/find_test.hpp"
#include "cases/normals_cases.hpp"
#include "gl/mesh_renderer.hpp"
#include "gpu_programs.hpp"
#include "normals.hpp"

namespace grader::probe {

using namespace cases::normals;

namespace {

GpuPrograms& gpu() { return gpu_programs({{"mesh", "mesh.vert", "mesh.frag"}}, {}); }

json render(const RenderTest& test)
{
    GpuPrograms& gpu = probe::gpu();
    RenderMesh const mesh{test.mesh.position, ex::vertex_normals(test.mesh.position, test.mesh.connectivity), {}, {},
                          test.mesh.connectivity};
    return rendered([&] { return render_mesh(gpu.gl(), gpu.program("mesh"), mesh, test.view, 0, 0); });
}

}  // namespace

void run_test(const std::string& name, ObservationWriter& out)
{
    if (run_gpu_test(name, out, gpu, render_tests(), render))
        return;
    Test const& test = cases::find_test(tests(), name);
    for (int k = 0; k < int(test.meshes.size()); ++k) {
        TestMesh const& mesh = test.meshes[k];
        if (test.function == Function::vertex_normals) {
            out.value(k, encode(ex::vertex_normals(mesh.position, mesh.connectivity)));
        } else {
            json rings = json::array();
            for (std::vector<int> const& ring : ex::one_ring(int(mesh.position.size()), mesh.connectivity))
                rings.push_back(ring);
            out.value(k, rings);
        }
    }
}

std::vector<std::string> all_tests() { return test_names(); }

}  // namespace grader::probe
