// The tangent_space tests, shared by the test program and the judge.
#pragma once

#include "cases/case_codec.hpp"

#include "scenes/mesh_view.hpp"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace grader::cases::tangent_space {

struct TriangleCase {
    std::string label;
    glm::vec3 p0, p1, p2;
    glm::vec2 uv0, uv1, uv2;
};

struct TangentMesh {
    std::string label;
    std::vector<glm::vec3> position, normal;
    std::vector<glm::vec2> uv;
    std::vector<glm::uvec3> connectivity;
    std::vector<int> free_vertices;  // where any unit tangent orthogonal to the normal is accepted
};

struct MapCase {
    std::string label;
    glm::vec3 T, B, N;  // the columns of TBN
    glm::vec3 rgb;
};

enum class Function { triangle_tangent, vertex_tangents, normal_from_map };

struct Test {
    std::string name;
    Function function;
    std::vector<TriangleCase> triangles;
    std::vector<TangentMesh> meshes;
    std::vector<MapCase> maps;
    int case_count() const;
};

struct RenderTest {
    std::string name, shows;
    TangentMesh mesh;
    MeshView view;
};

const std::vector<Test>& tests();
const std::vector<RenderTest>& render_tests();
std::vector<std::string> test_names();

// The inputs as data: what a student's program is sent under a seed (cases/sent_cases.hpp), without
// the labels, which say how each case was moved.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TriangleCase, p0, p1, p2, uv0, uv1, uv2)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TangentMesh, position, normal, uv, connectivity, free_vertices)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(MapCase, T, B, N, rgb)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Test, name, function, triangles, meshes, maps)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RenderTest, name, mesh, view)

}  // namespace grader::cases::tangent_space
