// The inputs of the normals tests, shared by the test program and the judge.
#pragma once

#include "cases/case_codec.hpp"

#include "scenes/mesh_view.hpp"

#include <glm/glm.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace grader::cases::normals {

struct TestMesh {
    std::string label;
    std::vector<glm::vec3> position;
    std::vector<glm::uvec3> connectivity;
};

enum class Function { vertex_normals, one_ring };

struct Test {
    std::string name;
    Function function;
    std::vector<TestMesh> meshes;
};

const std::vector<Test>& tests();

// A mesh lit with the student's normals.
struct RenderTest {
    std::string name, shows;
    TestMesh mesh;
    MeshView view;
};
const std::vector<RenderTest>& render_tests();

// Irregular spheres for `grader chart`: grids with jittered samples, projected on the unit
// sphere (so that the analytic normal is the position), at several resolutions.
std::vector<TestMesh> irregular_spheres();
std::vector<std::string> test_names();  // the numeric tests, then the renders

// The speed test's work for one block (a timed test: the probe's serve_timed, the judge's
// judge_speed): a height field of speed_columns x `rows` vertices, two triangles a cell (130050
// for 256 rows), drawn from `seed` (the grader's, new for every block): the heights, a jitter of
// the samples, each cell's diagonal, where the triangles' list begins and each triangle's first
// vertex, so that no two blocks share a connectivity and nothing can be computed ahead. A block
// times one function, which its seed says (the grader alternates its lowest bit); record k of
// its answer is row k's, as 32-bit words: the number of values the function returned (normals, or
// lists), then for each vertex of the row that has one, its normal (three floats) or its ring (its
// length, then its triangles).
inline constexpr std::uint32_t speed_columns = 256;
TestMesh speed_mesh(std::uint64_t seed, std::uint32_t rows);
Function speed_function(std::uint64_t seed);
const char* name_of(Function function);  // "vertex_normals", "one_ring"

// Whether some edge is traversed in the same direction by two triangles: the mesh's
// orientation is inconsistent (the notes' tetrahedron of section 3.1 is).
bool inconsistently_oriented(const TestMesh& mesh);

// The inputs as data: what a student's program is sent under a seed (cases/sent_cases.hpp), without
// the labels, which say how each case was moved.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TestMesh, position, connectivity)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Test, name, function, meshes)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RenderTest, name, mesh, view)

}  // namespace grader::cases::normals
