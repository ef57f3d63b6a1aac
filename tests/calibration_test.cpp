// Known-wrong implementations lose points on the tests that concern them. Each is the reference
// solution with one mistake a student makes (a mutation): the tests named must fail. Together
// with the alternatives that earn full marks (grading_test.cpp), this is the evidence that the
// tests separate right from wrong.
#include "support/grader_fixture.hpp"

#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

struct Mistake {
    std::string name, exercise;
    std::vector<Replacement> changes;
    std::set<std::string> must_fail;
};

void PrintTo(const Mistake& mistake, std::ostream* out) { *out << mistake.name; }

class Calibration : public ::testing::TestWithParam<Mistake> {};

TEST_P(Calibration, LosesPointsWhereItIsWrong)
{
    Mistake const& mistake = GetParam();
    nlohmann::json const report = grade_mutant(mistake.exercise, mistake.changes);
    ASSERT_FALSE(report.is_null());
    auto const& exercise = exercise_of(report, mistake.exercise);
    ASSERT_EQ(exercise["status"], "graded") << exercise["build"]["log"];
    for (std::string const& test : mistake.must_fail) {
        auto const& t = test_of(report, mistake.exercise, test);
        EXPECT_NE(t["status"], "passed") << mistake.name << " must fail " << test;
        EXPECT_EQ(t["score"], 0);
    }
    EXPECT_LT(exercise["score"], exercise["max_score"]);
}

std::vector<Mistake> mistakes()
{
    return {
        // barycentric
        {"unsigned_areas", "barycentric",
         {{"float const A_p23 = glm::dot(n, glm::cross(b - p, c - p));", "float const A_p23 = std::sqrt(A_123) * glm::length(glm::cross(b - p, c - p));"},
          {"float const A_p31 = glm::dot(n, glm::cross(c - p, a - p));", "float const A_p31 = std::sqrt(A_123) * glm::length(glm::cross(c - p, a - p));"},
          {"float const A_p12 = glm::dot(n, glm::cross(a - p, b - p));", "float const A_p12 = std::sqrt(A_123) * glm::length(glm::cross(a - p, b - p));"}},
         {"outside_signed", "inside_triangle"}},
        {"absolute_epsilon", "barycentric",
         {{"return glm::length(n) <= degenerate_epsilon * longest_edge_squared(a, b, c);", "return glm::length(n) <= 1e-6f;"}},
         {"huge_and_tiny", "inside_triangle"}},
        {"no_plane_test", "barycentric",
         {{"    if (std::abs(glm::dot(p - a, n)) > inside_epsilon * longest_edge)\n        return false;", ""}},
         {"inside_off_plane"}},
        {"no_parallel_guard", "barycentric",
         {{"    if (std::abs(along_normal) <= inside_epsilon * glm::length(dir))\n        return std::nullopt;  // parallel to the plane", ""}},
         {"ray_grazing_edge"}},
        {"hits_behind_the_origin", "barycentric",
         {{"    if (t < 0.0f)\n        return std::nullopt;  // behind the origin", ""}},
         {"ray_rejects"}},
        // bresenham
        {"first_octant_only", "bresenham",
         {{"bool const steep = std::abs(p1.y - p0.y) > std::abs(p1.x - p0.x);", "bool const steep = false;"}},
         {"all_octants", "axis_aligned", "long_lines"}},
        {"last_pixel_missing", "bresenham", {{"x <= p0.x + dx", "x < p0.x + dx"}}, {"single_pixel", "first_octant"}},
        {"rounding_off_by_half", "bresenham", {{"if (error > dx)", "if (error > 2 * dx)"}}, {"first_octant", "all_octants"}},
        // scanline
        {"no_depth_test", "scanline", {{"if (depth < canvas.depth[k])", "if (true)"}}, {"depth_test", "draw_order"}},
        {"depth_test_not_strict", "scanline", {{"if (depth < canvas.depth[k])", "if (depth <= canvas.depth[k])"}}, {"shared_edge"}},
        {"x_max_excluded", "scanline", {{"x <= span.x_max", "x < span.x_max"}}, {"fill", "color_interpolation"}},
        {"two_edges_only", "scanline",
         {{"{std::pair{p0, p1}, std::pair{p1, p2}, std::pair{p2, p0}}", "{std::pair{p0, p1}, std::pair{p1, p2}}"}},
         {"table_basic", "table_any_vertex_order", "fill"}},
        {"no_interpolation", "scanline",
         {{"canvas.color[k] = interpolate(*bary, v0.color, v1.color, v2.color);", "canvas.color[k] = v0.color;"}},
         {"color_interpolation"}},
        // matrices
        {"aspect_h_over_w", "matrices", {{"m[1][1] = aspect * f;", "m[1][1] = f / aspect;"}}, {"perspective", "frustum_corners"}},
        {"model_matrix_srt", "matrices",
         {{"return translation(t) * glm::mat4(R) * scaling(s);", "return scaling(s) * glm::mat4(R) * translation(t);"}},
         {"model_matrix"}},
        {"normal_matrix_without_inverse", "matrices",
         {{"return glm::transpose(glm::inverse(glm::mat3(model)));", "return glm::mat3(model);"}},
         {"normal_matrix"}},
        {"camera_without_fallback", "matrices",
         {{"if (glm::length(right) <= 1e-6f * glm::length(up)) {", "if (false) {"}},
         {"camera_up_parallel"}},
        {"view_without_rotating_eye", "matrices",
         {{"view[3] = glm::vec4(-O_transpose * eye, 1.0f);", "view[3] = glm::vec4(-eye, 1.0f);"}},
         {"view_matrix"}},
        {"rotation_axis_not_normalised", "matrices",
         {{"glm::vec3 const u = glm::normalize(axis);", "glm::vec3 const u = axis;"}},
         {"rotation_any_axis"}},
        {"no_homogenisation", "matrices", {{"return glm::vec3(q) / q.w;", "return glm::vec3(q);"}}, {"to_ndc"}},
    };
}

INSTANTIATE_TEST_SUITE_P(KnownWrong, Calibration, ::testing::ValuesIn(mistakes()),
                         [](const ::testing::TestParamInfo<Mistake>& info) { return info.param.name; });

}  // namespace
}  // namespace grader::testing
