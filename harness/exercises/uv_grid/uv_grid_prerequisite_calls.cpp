// What uv_grid's code may ask the prerequisite server (probes/prerequisite_server.hpp): the
// reference vertex_normals, of the mesh the student's grid made. Its input is not yet tied to
// the grids of the tests being run (the normals of any mesh can be asked): a program of uv_grid
// runs alone and after normals' (grade/program_turns.hpp), which leaves a channel through what
// outlives a program (the page cache) to a later grading of normals only.
#include "probes/prerequisite_server.hpp"

namespace grader::prerequisites {

CallerCases uv_grid_caller_cases(const std::vector<std::string>&)
{
    CallerCases caller;
    caller.functions = {"vertex_normals"};
    return caller;
}

}  // namespace grader::prerequisites
