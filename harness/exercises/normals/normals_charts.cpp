// The normals family: unweighted (the contract's, yours and the reference's), area- and
// angle-weighted (the harness's), against the analytic normals of irregular spheres.
#include "charts/families.hpp"

#include "exercises/normals/normals_cases.hpp"
#include "process/process.hpp"

#include <fmt/format.h>

#include <cmath>

namespace grader {

namespace {

using cases::normals::TestMesh;

enum class Weight { area, angle };

std::vector<glm::vec3> weighted_normals(const TestMesh& mesh, Weight weight)
{
    std::vector<glm::vec3> normal(mesh.position.size(), glm::vec3(0.0f));
    for (glm::uvec3 const& t : mesh.connectivity) {
        glm::vec3 const p[3] = {mesh.position[t.x], mesh.position[t.y], mesh.position[t.z]};
        glm::vec3 const n = glm::cross(p[1] - p[0], p[2] - p[0]);  // its length: twice the area
        if (glm::length(n) == 0)
            continue;
        for (int k = 0; k < 3; ++k) {
            float const angle = std::acos(glm::clamp(
                glm::dot(glm::normalize(p[(k + 1) % 3] - p[k]), glm::normalize(p[(k + 2) % 3] - p[k])), -1.0f, 1.0f));
            normal[t[k]] += weight == Weight::area ? n : angle * glm::normalize(n);
        }
    }
    for (glm::vec3& n : normal)
        if (glm::length(n) > 0)
            n = glm::normalize(n);
    return normal;
}

// The mean angle, in degrees, between the normals and the sphere's (the positions).
double mean_angle(const TestMesh& mesh, const std::vector<glm::vec3>& normals)
{
    double sum = 0;
    int count = 0;
    for (std::size_t v = 0; v < mesh.position.size() && v < normals.size(); ++v) {
        if (glm::length(normals[v]) == 0)
            continue;
        double const c = glm::dot(glm::dvec3(glm::normalize(normals[v])), glm::normalize(glm::dvec3(mesh.position[v])));
        sum += std::acos(std::clamp(c, -1.0, 1.0)) * 180 / 3.14159265358979;
        ++count;
    }
    return count ? sum / count : 180;
}

}  // namespace

std::vector<Chart> normals_charts(Measurer& measurer)
{
    std::vector<TestMesh> const meshes = cases::normals::irregular_spheres();
    Measurement const m = measurer.measure("normals", "measure_normals");
    Chart error{
        .id = "normals_error",
        .title = "Vertex normals: unweighted, area- and angle-weighted, against the analytic normals",
        .x_label = "triangles of the irregular sphere",
        .y_label = "mean angle to the sphere's normal (degrees)",
        .log_x = true,
        .log_y = true,
        .caption = "Irregular spheres (jittered grids projected on the sphere): every weighting converges, at second order, as the "
                   "mesh is refined. Which weighting is closest depends on the mesh; on these, angle weighting is, and area "
                   "weighting is not better than the notes' unweighted mean, which the contract asks for (a different weighting "
                   "fails the tests on purpose)."};
    Chart cost{
        .id = "normals_cost",
        .title = "Vertex normals: cost against error",
        .x_label = "time per call (ms)",
        .y_label = "mean angle to the sphere's normal (degrees)",
        .log_x = true,
        .log_y = true,
        .pareto = true,
        .caption = "The same meshes. Yours and the reference's are timed in their test programs; the weighted ones, written by the "
                   "harness, in the grader."};
    for (auto [name, o] : {std::pair{"unweighted, reference", &m.reference}, std::pair{"unweighted, yours", &m.student}}) {
        if (!*o)
            continue;
        ChartSeries e{name, {}}, c{name, {}};
        for (auto const& [k, value] : (*o)->values) {
            auto const normals = decode_vector(value.at("normals"), [](const json& n) { return decode_vec<3, float>(n); });
            double const angle = mean_angle(meshes.at(std::size_t(k)), normals);
            std::string const label = std::to_string(meshes[std::size_t(k)].connectivity.size());
            e.points.push_back({double(meshes[std::size_t(k)].connectivity.size()), angle, ""});
            c.points.push_back(cost_on_x(timing_from(value.at("ms")), angle, label + " triangles"));
        }
        error.series.push_back(e);
        cost.series.push_back(c);
    }
    for (auto [name, weight] : {std::pair{"area-weighted (harness)", Weight::area}, std::pair{"angle-weighted (harness)", Weight::angle}}) {
        ChartSeries e{name, {}}, c{name, {}};
        for (TestMesh const& mesh : meshes) {
            auto const start = Clock::now();
            std::vector<glm::vec3> const normals = weighted_normals(mesh, weight);
            double const ms = 1000 * seconds_since(start);
            double const angle = mean_angle(mesh, normals);
            e.points.push_back({double(mesh.connectivity.size()), angle, ""});
            c.points.push_back({ms, angle, std::to_string(mesh.connectivity.size()) + " triangles"});
        }
        error.series.push_back(e);
        cost.series.push_back(c);
    }
    add_problems(error, m);
    add_problems(cost, m);
    return {error, cost};
}

}  // namespace grader
