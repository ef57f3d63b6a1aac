// The inputs of the uv_grid tests, shared by the test program and the judge.
#pragma once

#include "cases/case_codec.hpp"

#include "scenes/mesh_view.hpp"

#include <glm/glm.hpp>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace grader::cases::uv_grid {

// A surface as data (a student's program is sent it under a seed: cases/sent_cases.hpp), and its
// functions made from the data (surface_functions).
enum class Shape { plane, sphere, cylinder, torus, terrain, drawn_terrain };

struct Surface {
    std::string name;
    Shape shape = Shape::plane;
    std::array<float, 6> numbers{};  // a drawn terrain's: x and y scales, amplitude, x frequency, phase, y frequency
    glm::mat3 turn{1.0f};            // the rotation it is turned by under a seed (cases/variation.hpp)
    std::function<glm::vec3(float, float)> S;
    std::function<glm::vec3(glm::vec3)> outward;  // the outward direction at a point; empty for none
};

// S and outward of a surface's shape, numbers and turn.
void surface_functions(Surface& surface);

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

// The inputs as data: what a student's program is sent under a seed (cases/sent_cases.hpp), without
// the names, which say how each surface was moved.
void to_json(nlohmann::json& j, const Surface& s);
void from_json(const nlohmann::json& j, Surface& s);
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Grid, surface, Nu, Nv)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Test, name, grids, fields)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RenderTest, name, grid, view)

}  // namespace grader::cases::uv_grid
