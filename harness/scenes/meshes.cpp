#include "meshes.hpp"

#include <cmath>

namespace grader {

namespace {

void add_triangle(std::vector<SceneVertex>& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 na, glm::vec3 nb,
                  glm::vec3 nc)
{
    glm::vec3 const cross = glm::cross(b - a, c - a);
    if (glm::length(cross) < 1e-12f)
        return;  // the sphere's poles: a zero-area triangle draws nothing
    glm::vec3 const center = (a + b + c) / 3.0f, normal = glm::normalize(cross);
    mesh.push_back({a, na, center, normal});
    mesh.push_back({b, nb, center, normal});
    mesh.push_back({c, nc, center, normal});
}

}  // namespace

std::vector<SceneVertex> sphere_mesh(int slices, int stacks)
{
    float const pi = 3.14159265358979f;
    auto const point = [&](int i, int j) {
        float const phi = 2 * pi * float(i) / float(slices), theta = pi * float(j) / float(stacks);
        return glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
    };
    std::vector<SceneVertex> mesh;
    for (int i = 0; i < slices; ++i)
        for (int j = 0; j < stacks; ++j) {
            glm::vec3 const p00 = point(i, j), p10 = point(i + 1, j), p01 = point(i, j + 1), p11 = point(i + 1, j + 1);
            add_triangle(mesh, p00, p01, p11, p00, p01, p11);  // counter-clockwise seen from outside
            add_triangle(mesh, p00, p11, p10, p00, p11, p10);
        }
    return mesh;
}

std::vector<SceneVertex> plane_mesh(int n)
{
    std::vector<SceneVertex> mesh;
    glm::vec3 const up(0, 1, 0);
    auto const point = [&](int i, int j) { return glm::vec3(-1 + 2 * float(i) / float(n), 0, -1 + 2 * float(j) / float(n)); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            glm::vec3 const p00 = point(i, j), p10 = point(i + 1, j), p01 = point(i, j + 1), p11 = point(i + 1, j + 1);
            add_triangle(mesh, p00, p01, p11, up, up, up);
            add_triangle(mesh, p00, p11, p10, up, up, up);
        }
    return mesh;
}

}  // namespace grader
