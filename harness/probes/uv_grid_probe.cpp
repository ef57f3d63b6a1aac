#include "probe.hpp"

#include "cases/find_test.hpp"
#include "cases/uv_grid_cases.hpp"
#include "uv_grid.hpp"

namespace grader::probe {

using namespace cases::uv_grid;

void run_test(const std::string& name, ObservationWriter& out)
{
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

std::vector<std::string> all_tests() { return cases::test_names(tests()); }

}  // namespace grader::probe
