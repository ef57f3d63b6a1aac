#include "normals_cases.hpp"

#include "cases/find_test.hpp"
#include "cases/seed.hpp"
#include "cases/variation.hpp"

#include "scenes/grid.hpp"

#include <cmath>
#include <functional>
#include <set>
#include <utility>

namespace grader::cases::normals {

namespace {

using glm::uvec3;
using glm::vec3;

float const pi = 3.14159265358979f;

TestMesh grid(std::string label, int Nu, int Nv, const std::function<vec3(float, float)>& S)
{
    GridMesh const g = grid_mesh(S, Nu, Nv);
    return {std::move(label), g.position, g.connectivity};
}

TestMesh sphere_grid()
{
    return grid("a sphere grid 10x7 (poles and seam included)", 10, 7, [](float u, float v) {
        return vec3(std::sin(pi * v) * std::cos(2 * pi * u), std::sin(pi * v) * std::sin(2 * pi * u), -std::cos(pi * v));
    });
}

TestMesh irregular_grid()
{
    return grid("an irregular height field 6x5", 6, 5, [](float u, float v) {
        return vec3(u + 0.07f * std::sin(13 * v), v + 0.05f * std::cos(7 * u), 0.3f * std::sin(3 * u + 2 * v));
    });
}

// Drawn for each student (cases/seed.hpp): height fields of 4x4 to 8x8 vertices, their samples
// moved in x and y (never folding a cell) and their heights waves of any phase.
std::vector<TestMesh> drawn_height_fields()
{
    Draw draw("normals.irregular_mesh");
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    std::vector<TestMesh> meshes;
    for (int k = 0; k < 2; ++k) {
        int const Nu = draw.integer(4, 8), Nv = draw.integer(4, 8);
        // x = u + a sin(f v + p): each shift's slope a f is at most 0.5, so the cells keep their orientation
        float const a[] = {in(0, 0.05), in(0, 0.05), in(0.1, 0.5)};
        float const f[] = {in(1, 10), in(1, 10), in(1, 5), in(1, 5)};
        float const p[] = {in(0, 2 * pi), in(0, 2 * pi), in(0, 2 * pi)};
        meshes.push_back(grid("a height field " + std::to_string(Nu) + "x" + std::to_string(Nv) + " drawn for you", Nu, Nv,
                              [=](float u, float v) {
                                  return vec3(u + a[0] * std::sin(f[0] * v + p[0]), v + a[1] * std::cos(f[1] * u + p[1]),
                                              a[2] * std::sin(f[2] * u + f[3] * v + p[2]));
                              }));
    }
    return meshes;
}

// The cube of 24 vertices: four per face, so that its edges stay sharp.
TestMesh cube_24()
{
    TestMesh mesh{"a cube of 24 vertices", {}, {}};
    vec3 const axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int axis = 0; axis < 3; ++axis)
        for (float side : {-1.0f, 1.0f}) {
            vec3 const n = side * axes[axis], t = axes[(axis + 1) % 3], b = side * axes[(axis + 2) % 3];
            unsigned const base = unsigned(mesh.position.size());
            for (vec3 corner : {n - t - b, n + t - b, n + t + b, n - t + b})
                mesh.position.push_back(corner);
            mesh.connectivity.push_back({base, base + 1, base + 2});
            mesh.connectivity.push_back({base, base + 2, base + 3});
        }
    return mesh;
}

TestMesh tetrahedron(std::string label, std::vector<uvec3> connectivity)
{
    return {std::move(label), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, std::move(connectivity)};
}

TestMesh notes_outward_tetrahedron()
{
    return tetrahedron("the notes' tetrahedron of 1.4 (outward)", {{0, 1, 3}, {0, 3, 2}, {0, 2, 1}, {1, 2, 3}});
}

TestMesh notes_inconsistent_tetrahedron()
{
    return tetrahedron("the notes' tetrahedron of 3.1 ({0,1,2} and {0,2,3} face inwards)", {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}});
}

TestMesh degenerate_mesh()
{
    // vertex 4: only a zero-area triangle; vertex 5: isolated; triangle {0,1,2} repeated;
    // vertex 6-7: a triangle and the same triangle reversed (their normals cancel)
    return {"zero-area and repeated triangles, isolated vertices",
            {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.5f}, {2, 2, 2}, {5, 5, 5}, {3, 0, 0}, {3, 1, 0}, {4, 0, 0}},
            {{0, 1, 2}, {0, 1, 2}, {1, 3, 2}, {0, 4, 0}, {1, 4, 4}, {6, 7, 8}, {8, 7, 6}, {2, 3, 4}}};
}

TestMesh tiny_triangles()
{
    TestMesh mesh = notes_outward_tetrahedron();
    mesh.label = "the outward tetrahedron scaled by 1e-4";
    for (vec3& p : mesh.position)
        p *= 1e-4f;
    return mesh;
}

std::vector<Test> make_tests()
{
    return {
        {"tetrahedron", Function::vertex_normals, {notes_outward_tetrahedron()}},
        {"sphere_grid", Function::vertex_normals, {sphere_grid()}},
        {"irregular_mesh", Function::vertex_normals, {irregular_grid()}},
        {"cube_24_vertices", Function::vertex_normals, {cube_24()}},
        {"degenerate_triangles", Function::vertex_normals, {degenerate_mesh(), tiny_triangles()}},
        {"inconsistent_orientation", Function::vertex_normals, {notes_inconsistent_tetrahedron()}},
        {"one_ring", Function::one_ring, {notes_outward_tetrahedron(), irregular_grid()}},
        {"one_ring_degenerate", Function::one_ring, {degenerate_mesh()}},
        {"speed", Function::vertex_normals, {}},  // both functions, on speed_mesh(): a timed test
    };
}

// A drawn shear, x_i += k x_j (k = 1 or -1, i and j two axes): exact on integer coordinates (a
// zero-area triangle stays one, a triangle and its reverse still cancel), and not a rotation: the
// face normals change otherwise than the positions, so a public answer turned is no answer (red
// team 8 mapped those back).
glm::mat3 drawn_shear(Draw& draw)
{
    int const i = draw.integer(0, 2), j = (i + draw.integer(1, 2)) % 3;
    glm::mat3 shear(1.0f);
    shear[j][i] = draw.integer(0, 1) == 1 ? 1.0f : -1.0f;
    return shear;
}

// The triangles in a drawn order, each beginning at a drawn one of its vertices (the same
// orientation): the renumbering cannot be read off the connectivity.
void reorder_triangles(std::vector<uvec3>& connectivity, Draw& draw)
{
    std::vector<unsigned> const order = drawn_renumbering(connectivity.size(), draw);
    std::vector<uvec3> reordered(connectivity.size());
    for (std::size_t k = 0; k < connectivity.size(); ++k) {
        int const first = draw.integer(0, 2);
        uvec3 const& t = connectivity[k];
        reordered[order[k]] = {t[first], t[(first + 1) % 3], t[(first + 2) % 3]};
    }
    connectivity = std::move(reordered);
}

// Under a seed: every mesh sheared (drawn_shear), turned by a rotation that sends the axes to one
// another, none in place (cases/variation.hpp: the coordinates exact, zero-area triangles still
// zero), its vertices renumbered and its triangles reordered in drawn orders: other positions,
// other normals, other one-rings.
void move(Test& test, Draw& draw)
{
    Turn const turn = axes_turn(draw);
    glm::mat3 const shear = drawn_shear(draw);
    for (TestMesh& mesh : test.meshes) {
        std::vector<unsigned> const renumbered = drawn_renumbering(mesh.position.size(), draw);
        std::vector<vec3> position(mesh.position.size());
        for (std::size_t k = 0; k < position.size(); ++k)
            position[renumbered[k]] = turn(shear * mesh.position[k]);
        mesh.position = position;
        for (uvec3& t : mesh.connectivity)
            t = {renumbered[t.x], renumbered[t.y], renumbered[t.z]};
        reorder_triangles(mesh.connectivity, draw);
        mesh.label = moved(mesh.label, "sheared, " + turn.text + ", its vertices renumbered and its triangles reordered");
    }
}

// A render's mesh moved by a drawn linear map near the identity (each entry within 0.15 of it,
// its determinant positive: what faced outwards still does), and its view turned: the normals
// to light it are new.
void move_render(RenderTest& test, Draw& draw)
{
    glm::mat3 map(1.0f);
    do
        for (int c = 0; c < 3; ++c)
            map[c] += vec3{draw.uniform(-0.15, 0.15), draw.uniform(-0.15, 0.15), draw.uniform(-0.15, 0.15)};
    while (glm::determinant(map) < 0.5f);
    for (vec3& p : test.mesh.position)
        p = test.view.target + map * (p - test.view.target);
    turn_view(test.view, draw);
}

}  // namespace


const std::vector<Test>& tests()
{
    return tests_for_seed<Test>("normals", make_tests, move, "irregular_mesh", &Test::meshes, drawn_height_fields);
}

const std::vector<RenderTest>& render_tests()
{
    return tests_for_seed<RenderTest>("normals", [] {
        TestMesh sphere = grid("a sphere grid 24x13", 24, 13, [](float u, float v) {
            return vec3(std::sin(pi * v) * std::cos(2 * pi * u), std::sin(pi * v) * std::sin(2 * pi * u), -std::cos(pi * v));
        });
        MeshView sphere_view;
        sphere_view.eye = {0.4f, -3.0f, 1.2f};
        sphere_view.up = {0, 0, 1};
        sphere_view.light = {-2.5f, -3.0f, 3.5f};
        TestMesh terrain = irregular_grid();
        MeshView terrain_view;
        terrain_view.eye = {0.5f, -0.75f, 1.3f};
        terrain_view.target = {0.5f, 0.45f, 0};
        terrain_view.up = {0, 0, 1};
        terrain_view.light = {-1.0f, -1.5f, 2.5f};
        return std::vector<RenderTest>{
            {"render_sphere", "a sphere grid lit with your normals: smooth, and lit from outside", sphere, sphere_view},
            {"render_irregular", "the irregular height field lit with your normals", terrain, terrain_view},
        };
    }, move_render);
}

TestMesh speed_mesh(std::uint64_t seed, std::uint32_t rows)
{
    cases::SplitMix64 random(seed);
    auto next = [&] { return random.next(); };
    auto unit = [&] { return float(next() >> 40) * (1.0f / float(1 << 24)); };  // in [0, 1)
    std::uint32_t const columns = speed_columns;
    TestMesh mesh;
    mesh.label = "a height field of " + std::to_string(columns) + "x" + std::to_string(rows) + " vertices drawn as the test ran";
    mesh.position.reserve(std::size_t(columns) * rows);
    for (std::uint32_t row = 0; row < rows; ++row)
        for (std::uint32_t column = 0; column < columns; ++column)  // jittered by a quarter of a cell at most
            mesh.position.emplace_back(float(column) + 0.5f * unit() - 0.25f, float(row) + 0.5f * unit() - 0.25f, 4 * unit());
    if (rows < 2)
        return mesh;
    std::size_t const cells = std::size_t(columns - 1) * (rows - 1);
    mesh.connectivity.resize(2 * cells);
    std::size_t const begin = next() % mesh.connectivity.size();  // where the list begins: the rows' order turned
    std::size_t at = begin;
    std::uint64_t bits = 0;
    for (std::size_t cell = 0; cell < cells; ++cell) {
        if (cell % 64 == 0)
            bits = next();
        std::uint32_t const row = std::uint32_t(cell / (columns - 1)), column = std::uint32_t(cell % (columns - 1));
        std::uint32_t const v00 = row * columns + column, v10 = v00 + 1, v01 = v00 + columns, v11 = v01 + 1;
        bool const other_diagonal = bits & 1, turned = bits & 2;  // the cell's diagonal; each triangle's first vertex
        bits >>= 2;
        glm::uvec3 t0 = other_diagonal ? glm::uvec3(v00, v10, v01) : glm::uvec3(v00, v10, v11);
        glm::uvec3 t1 = other_diagonal ? glm::uvec3(v10, v11, v01) : glm::uvec3(v00, v11, v01);
        if (turned) {
            t0 = {t0[1], t0[2], t0[0]};
            t1 = {t1[2], t1[0], t1[1]};
        }
        mesh.connectivity[at] = t0;
        mesh.connectivity[(at + 1) % mesh.connectivity.size()] = t1;
        at = (at + 2) % mesh.connectivity.size();
    }
    return mesh;
}

Function speed_function(std::uint64_t seed) { return seed & 1 ? Function::one_ring : Function::vertex_normals; }

const char* name_of(Function function) { return function == Function::one_ring ? "one_ring" : "vertex_normals"; }

std::vector<std::string> test_names() { return cases::test_names(tests(), render_tests()); }

std::vector<TestMesh> irregular_spheres()
{
    std::vector<TestMesh> meshes;
    for (int n : {8, 16, 32, 64}) {
        TestMesh mesh = grid("an irregular sphere " + std::to_string(n) + "x" + std::to_string(n / 2 + 1), n, n / 2 + 1,
                             [n](float u, float v) {
                                 // jitter inside the cell (deterministic), away from the poles and the seam
                                 float const ju = 0.35f * std::sin(91.7f * u + 37.1f * v) / float(n);
                                 float const jv = 0.35f * std::cos(53.3f * u - 71.9f * v) / float(n);
                                 float const uu = u + (u > 0 && u < 1 ? ju : 0), vv = 0.08f + 0.84f * (v + (v > 0 && v < 1 ? jv : 0));
                                 return vec3(std::sin(pi * vv) * std::cos(2 * pi * uu), std::sin(pi * vv) * std::sin(2 * pi * uu),
                                             -std::cos(pi * vv));
                             });
        meshes.push_back(mesh);
    }
    return meshes;
}

bool inconsistently_oriented(const TestMesh& mesh)
{
    std::set<std::pair<unsigned, unsigned>> directed;
    for (uvec3 const& t : mesh.connectivity)
        for (int k = 0; k < 3; ++k) {
            std::pair<unsigned, unsigned> const edge{t[k], t[(k + 1) % 3]};
            if (edge.first != edge.second && !directed.insert(edge).second)
                return true;
        }
    return false;
}

}  // namespace grader::cases::normals
