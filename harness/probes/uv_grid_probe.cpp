#include "probe.hpp"

#include "cases/find_test.hpp"
#include "cases/uv_grid_cases.hpp"
#include "gl/mesh_renderer.hpp"
#include "gl/texture.hpp"
#include "gpu_programs.hpp"
#include "scenes/textures.hpp"
#include "uv_grid.hpp"

namespace grader::probe {

using namespace cases::uv_grid;

namespace {

GpuPrograms& gpu() { return gpu_programs({{"mesh", "mesh.vert", "mesh.frag"}}, {}); }

json render(const RenderTest& test)
{
    GpuPrograms& g = gpu();
    static GLuint const checker = upload_color_texture(g.gl(), checker_texture(256, 8));
    ex::Mesh const m = ex::parametric_grid(test.grid.surface.S, test.grid.Nu, test.grid.Nv);
    RenderMesh const mesh{m.position, m.normal, m.uv, {}, m.connectivity};
    return rendered([&] { return render_mesh(g.gl(), g.program("mesh"), mesh, test.view, checker, 0); });
}

}  // namespace

void run_test(const std::string& name, ObservationWriter& out)
{
    if (run_gpu_test(name, out, gpu, render_tests(), render))
        return;
    Test const& test = cases::find_test(tests(), name);
    for (int k = 0; k < int(test.grids.size()); ++k) {
        Grid const& grid = test.grids[k];
        ex::Mesh const mesh = ex::parametric_grid(grid.surface.S, grid.Nu, grid.Nv);
        out.value(k, {{"position", encode(mesh.position)},
                      {"normal", encode(mesh.normal)},
                      {"uv", encode(mesh.uv)},
                      {"connectivity", encode(mesh.connectivity)}});
    }
}

std::vector<std::string> all_tests() { return test_names(); }

}  // namespace grader::probe
