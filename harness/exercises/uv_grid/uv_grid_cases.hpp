// The inputs of the uv_grid tests, shared by the test program and the judge.
#pragma once

#include "scenes/mesh_view.hpp"

#include <glm/glm.hpp>

#include <functional>
#include <string>
#include <vector>

namespace grader::cases::uv_grid {

struct Surface {
    std::string name;
    std::function<glm::vec3(float, float)> S;
    std::function<glm::vec3(glm::vec3)> outward;  // the outward direction at a point; empty for none
};

struct Grid {
    Surface surface;
    int Nu, Nv;
};

// What a test judges of the mesh, so that one mistake does not cost every test.
enum Field : unsigned {
    positions = 1,     // position and uv, and how many triangles
    triangles = 2,     // the connectivity, triangle by triangle
    normals = 4,       // the normals' values
    orientation = 8,   // the normals point outwards
};

struct Test {
    std::string name;
    std::vector<Grid> grids;
    unsigned fields;
};

const std::vector<Test>& tests();

// The checker texture on the student's grid.
struct RenderTest {
    std::string name, shows;
    Grid grid;
    MeshView view;
};
const std::vector<RenderTest>& render_tests();
std::vector<std::string> test_names();  // the numeric tests, then the renders

}  // namespace grader::cases::uv_grid
