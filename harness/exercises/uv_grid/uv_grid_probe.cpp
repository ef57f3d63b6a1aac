#include "probes/probe.hpp"
#include "observation/timing.hpp"

#include "cases/find_test.hpp"
#include "exercises/uv_grid/uv_grid_cases.hpp"
#include "gl/mesh_renderer.hpp"
#include "gl/texture.hpp"
#include "probes/gpu_programs.hpp"
#include "scenes/textures.hpp"
#include "uv_grid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace grader::probe {

using namespace cases::uv_grid;

namespace {

GpuPrograms& gpu() { return gpu_programs({{"mesh", "mesh.vert", "mesh.frag"}}, {}); }

json render(const RenderTest& test)
{
    GpuPrograms& g = gpu();
    static GLuint const checker = upload_color_texture(g.gl(), checker_texture(32, 8));
    ex::Mesh const m = ex::parametric_grid(test.grid.surface.S, test.grid.Nu, test.grid.Nv);
    RenderMesh const mesh{m.position, m.normal, m.uv, {}, m.connectivity};
    return rendered([&] { return render_mesh(g.gl(), g.program("mesh"), mesh, sized(test.view), checker, 0); });
}

// For `grader chart`: the student's sphere grids at growing resolutions, the time to build each
// and to draw it (256x256, textured), medians of a few.
void measure_grid(ObservationWriter& out)
{
    GpuPrograms& g = gpu();
    static GLuint const checker = upload_color_texture(g.gl(), checker_texture(32, 8));
    Surface const sphere = render_tests().front().grid.surface;
    MeshView view = render_tests().front().view;
    view.width = view.height = 256;
    auto const draw = [&](const ex::Mesh& m) {
        return render_mesh(g.gl(), g.program("mesh"), RenderMesh{m.position, m.normal, m.uv, {}, m.connectivity}, view, checker, 0);
    };
    // the image error: against the same sphere at 256 x 129, which no coarser grid changes visibly
    Image converged;
    try {
        converged = draw(ex::parametric_grid(sphere.S, 256, 129));
    } catch (std::invalid_argument const&) {
    }
    int k = 0;
    for (int n : {4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128}) {
        std::vector<double> build_ms, draw_ms;
        ex::Mesh m;
        for (int round = 0; round < 5; ++round) {
            auto const start = std::chrono::steady_clock::now();
            m = ex::parametric_grid(sphere.S, n, n / 2 + 1);
            auto const built = std::chrono::steady_clock::now();
            json const image = rendered([&] { return draw(m); });
            build_ms.push_back(std::chrono::duration<double, std::milli>(built - start).count());
            draw_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - built).count());
        }
        double image_error = -1;  // the mean difference to the converged image, in levels
        if (converged.width && mesh_problem(RenderMesh{m.position, m.normal, m.uv, {}, m.connectivity}).empty()) {
            Image const image = draw(m);
            double sum = 0;
            for (std::size_t c = 0; c < image.rgba.size(); ++c)
                if (c % 4 != 3)
                    sum += std::abs(int(image.rgba[c]) - int(converged.rgba[c]));
            image_error = sum / double(image.rgba.size() / 4 * 3);
        }
        out.value(k++, {{"Nu", n}, {"Nv", n / 2 + 1}, {"position", encode(m.position)}, {"connectivity", encode(m.connectivity)},
                        {"build_ms", timing_json(build_ms)}, {"draw_ms", timing_json(draw_ms)}, {"image_error", image_error}});
    }
}

}  // namespace

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "measure_grid")
        return measure_grid(out);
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
