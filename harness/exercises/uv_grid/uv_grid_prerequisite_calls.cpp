// What uv_grid's code may ask the prerequisite server (probes/prerequisite_server.hpp): the
// reference vertex_normals of a mesh whose positions are those of one of the grids of the tests
// being run (the reference grid's samples). Nothing of the normals tests: their meshes are not
// uv_grid's.
#include "uv_grid.hpp"
#include "uv_grid_cases.hpp"

#include "probes/prerequisite_server.hpp"

#include <algorithm>

namespace grader::prerequisites {

CallerCases uv_grid_caller_cases(const std::vector<std::string>& tests)
{
    CallerCases caller;
    caller.functions = {"vertex_normals"};
    auto const asked = [&](const std::string& name) { return std::find(tests.begin(), tests.end(), name) != tests.end(); };
    auto const add = [&](const cases::uv_grid::Grid& grid) {
        caller.point_sets.push_back(ex::parametric_grid(grid.surface.S, grid.Nu, grid.Nv).position);
    };
    for (cases::uv_grid::Test const& test : cases::uv_grid::tests())
        if (asked(test.name))
            for (cases::uv_grid::Grid const& grid : test.grids)
                add(grid);
    for (cases::uv_grid::RenderTest const& test : cases::uv_grid::render_tests())
        if (asked(test.name))
            add(test.grid);
    return caller;
}

}  // namespace grader::prerequisites
