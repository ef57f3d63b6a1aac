// Known-wrong implementations lose points on the tests that concern them. Each is the reference
// solution with one mistake a student makes (a mutation): the tests named must fail. Together
// with the alternatives that earn full marks (grading_test.cpp), this is the evidence that the
// tests separate right from wrong.
#include "support/grader_fixture.hpp"

#include "catalog/catalog.hpp"

#include <gtest/gtest.h>

#include <set>

namespace grader::testing {
namespace {

struct Mistake {
    std::string name, exercise;
    std::vector<Replacement> changes;
    std::set<std::string> must_fail;
    std::string file = "";  // the file changed, when not the exercise's source file
    std::set<std::string> must_pass = {};  // tests the mistake must not cost: one mistake, the tests of it only
};

void PrintTo(const Mistake& mistake, std::ostream* out) { *out << mistake.name; }

class Calibration : public ::testing::TestWithParam<Mistake> {};

// Without a seed (the public cases, a student's own runs) and under one (the cases moved and
// drawn for a student, cases/variation.hpp): the moved cases still test what they were made for.
TEST_P(Calibration, LosesPointsWhereItIsWrong)
{
    Mistake const& mistake = GetParam();
    for (std::string const seed : {"", "mallory"}) {
        nlohmann::json const report =
            grade_mutant(mistake.exercise, mistake.changes, mistake.file,
                         seed.empty() ? std::vector<std::string>{} : std::vector<std::string>{"--seed", seed});
        ASSERT_FALSE(report.is_null());
        auto const& exercise = exercise_of(report, mistake.exercise);
        ASSERT_EQ(exercise["status"], "graded") << exercise["build"]["log"];
        for (std::string const& test : mistake.must_fail) {
            auto const& t = test_of(report, mistake.exercise, test);
            EXPECT_NE(t["status"], "passed") << mistake.name << " must fail " << test << " (seed \"" << seed << "\")";
            if (t.contains("render"))  // continuous: a wrong formula keeps at most the blob cap
                EXPECT_LE(t["score"].get<double>(), 0.25 * t["max_score"].get<double>()) << mistake.name << ", " << test;
            else
                EXPECT_EQ(t["score"], 0) << mistake.name << ", " << test << " (seed \"" << seed << "\")";
        }
        for (std::string const& test : mistake.must_pass)
            EXPECT_EQ(test_of(report, mistake.exercise, test)["status"], "passed")
                << mistake.name << " must not cost " << test << " (seed \"" << seed << "\")";
        EXPECT_LT(exercise["score"], exercise["max_score"]);
    }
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
        {"correct_but_copies_the_vector_at_each_step", "bresenham",
         {{"        pixels.push_back({x, y});",
           "        std::vector<glm::ivec2> longer = pixels;  // a copy per pixel: quadratic\n"
           "        longer.push_back({x, y});\n        pixels = longer;"}},
         {"speed"}},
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
        {"aspect_h_over_w", "matrices", {{"m[1][1] = aspect * f;", "m[1][1] = f / aspect;"}}, {"perspective", "frustum_corners"},
         "", {"depth_precision"}},
        {"fov_in_degrees", "matrices",
         {{"float const f = 1.0f / std::tan(fov / 2.0f);", "float const f = 1.0f / std::tan(glm::radians(fov) / 2.0f);"}},
         {"perspective", "frustum_corners"}, "", {"depth_precision", "to_ndc"}},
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
        // normals
        {"area_weighted_normals", "normals", {{"glm::vec3 const unit = glm::normalize(n);", "glm::vec3 const unit = n;"}},
         {"irregular_mesh", "sphere_grid"}},
        {"inverted_winding", "normals", {{"glm::vec3 const n = glm::cross(b - a, c - a);", "glm::vec3 const n = glm::cross(c - a, b - a);"}},
         {"tetrahedron", "sphere_grid", "cube_24_vertices", "render_sphere", "render_irregular"}},
        {"zero_area_triangles_used", "normals", {{"            continue;  // zero area: no normal", "            {}"}},
         {"degenerate_triangles"}},
        {"nan_for_isolated_vertices", "normals",
         {{"n = length > 1e-6f ? n / length : glm::vec3(0.0f);", "n = n / length;"}}, {"degenerate_triangles"}},
        {"one_ring_lists_a_triangle_twice", "normals",
         {{"if (triangles.empty() || triangles.back() != k_tri)  // increasing, and once per triangle", "if (true)"}},
         {"one_ring_degenerate"}},
        // uv_grid
        {"inverted_triangles", "uv_grid",
         {{"glm::uvec3 const triangle_1 = {idx, idx + 1 + Nv, idx + 1};", "glm::uvec3 const triangle_1 = {idx, idx + 1, idx + 1 + Nv};"},
          {"glm::uvec3 const triangle_2 = {idx, idx + Nv, idx + 1 + Nv};", "glm::uvec3 const triangle_2 = {idx, idx + 1 + Nv, idx + Nv};"}},
         {"triangle_order", "sphere", "cylinder", "render_sphere", "render_torus"}},
        {"u_and_v_swapped_in_the_index", "uv_grid",
         {{"mesh.position[kv + Nv * ku] = S(u, v);", "mesh.position[ku + Nu * kv] = S(u, v);"}}, {"counts_and_layout", "sphere"}},
        {"u_over_nu_not_nu_minus_1", "uv_grid", {{"float const u = ku / (Nu - 1.0f);", "float const u = ku / float(Nu);"}},
         {"counts_and_layout", "cylinder", "render_torus", "render_terrain"}},
        {"no_guard_for_small_sizes", "uv_grid", {{"    if (Nu < 2 || Nv < 2)\n        return mesh;", "    if (Nu < 1 || Nv < 1)\n        return mesh;"}},
         {"degenerate_sizes"}},
        // tangent_space
        {"tangent_without_handedness", "tangent_space",
         {{"        } else if (glm::dot(glm::cross(N, T), B_sum[v]) < 0.0f) {\n            w = -1.0f;  // a mirrored island: B lies opposite cross(N, T)\n        }",
           "        }"}},
         {"vertex_tangents_mirrored", "render_mirrored_sphere"}},
        {"b_from_the_wrong_cross_product", "tangent_space",
         {{"glm::dot(glm::cross(N, T), B_sum[v]) < 0.0f", "glm::dot(glm::cross(T, N), B_sum[v]) < 0.0f"}},
         {"vertex_tangents_plane", "vertex_tangents_mirrored", "render_brick_wall", "render_mirrored_sphere"}},
        {"tangent_not_orthogonalised", "tangent_space",
         {{"glm::vec3 T = T_sum[v] - glm::dot(T_sum[v], N) * N;  // Gram-Schmidt against the normal", "glm::vec3 T = T_sum[v];"}},
         {"vertex_tangents_sphere"}},
        {"no_check_of_the_uv_determinant", "tangent_space",
         {{"    if (std::abs(det) <= tangent_epsilon * glm::length(d0) * glm::length(d2))\n        return std::nullopt;  // no frame: equal or collinear uvs\n", ""}},
         {"triangle_tangent_degenerate", "vertex_tangents_degenerate_uvs"}},
        {"normal_map_not_decoded", "tangent_space",
         {{"vec3 n_tangent = 2.0 * rgb - vec3(1.0);", "vec3 n_tangent = rgb;"}}, {"normal_from_map", "render_brick_wall"},
         "shaders/normal_map.glsl"},
        {"normal_map_not_normalised", "tangent_space",
         {{"return normalize(TBN * n_tangent);", "return TBN * n_tangent;"}}, {"normal_from_map"}, "shaders/normal_map.glsl"},
        // parallax (the list, and the notes' loop that walks up from the base)
        {"parallax_without_the_division_by_vz", "parallax",
         {{"return uv + h * height_scale * V_tangent.xy / max(V_tangent.z, 0.1);", "return uv + h * height_scale * V_tangent.xy;"}},
         {"parallax_offset", "render_parallax"}},
        {"parallax_with_the_wrong_sign", "parallax",
         {{"return uv + h * height_scale * V_tangent.xy / max(V_tangent.z, 0.1);", "return uv - h * height_scale * V_tangent.xy / max(V_tangent.z, 0.1);"}},
         {"parallax_offset", "render_parallax", "render_grazing"}},
        {"parallax_without_the_clamp", "parallax",
         {{"return uv + h * height_scale * V_tangent.xy / max(V_tangent.z, 0.1);", "return uv + h * height_scale * V_tangent.xy / V_tangent.z;"}},
         {"parallax_grazing"}},
        {"steep_without_interpolation", "parallax", {{"            return uv + t_hit * top;", "            return uv + t * top;"}},
         {"steep_march", "steep_one_step"}},
        {"the_notes_loop_from_the_base", "parallax",
         {{"vec2 steep_parallax_uv(vec2 uv, vec3 V_tangent, float height_scale, int steps)\n{",
           "vec2 steep_parallax_uv(vec2 uv, vec3 V_tangent, float height_scale, int steps)\n{\n"
           "    float step_size = 1.0 / float(steps);\n"
           "    float current_depth = 0.0;\n"
           "    vec2 delta_uv = V_tangent.xy / max(V_tangent.z, 0.1) * height_scale / float(steps);\n"
           "    vec2 current_uv = uv;\n"
           "    float current_height = texture(height_map, current_uv).r;\n"
           "    for (int i = 0; i < steps; i++) {\n"
           "        if (current_depth >= current_height)\n"
           "            break;\n"
           "        current_uv += delta_uv;\n"
           "        current_height = texture(height_map, current_uv).r;\n"
           "        current_depth += step_size;\n"
           "    }\n"
           "    return current_uv;\n"
           "}\n\n"
           "vec2 march_from_the_top(vec2 uv, vec3 V_tangent, float height_scale, int steps)\n{"}},
         {"steep_visible_crossing", "steep_march"}},
        // phong (the list, and the guards of the contract)
        {"no_diffuse_clamp", "phong", {{"max(n_dot_l, 0.0)", "n_dot_l"}},
         {"phong_light_behind", "render_flat", "render_gouraud", "render_phong", "render_lights"}},
        {"specular_times_albedo", "phong",
         {{"pow(max(dot(u_r, V), 0.0), shininess) * light_color", "pow(max(dot(u_r, V), 0.0), shininess) * light_color * albedo"}},
         {"phong_specular", "phong_all_terms", "render_flat", "render_phong", "render_lights"}},
        {"reflection_wrong_sign", "phong", {{"vec3 u_r = 2.0 * n_dot_l * N - L;", "vec3 u_r = L - 2.0 * n_dot_l * N;"}},
         {"phong_specular", "phong_all_terms", "render_phong", "render_lights", "render_toon"}},
        {"fog_the_wrong_way", "phong",
         {{"return (1.0 - gamma) * color + gamma * fog_color;", "return gamma * color + (1.0 - gamma) * fog_color;"}},
         {"fog", "render_fog"}},
        {"toon_rounding", "phong", {{"return floor(color * levels) / levels;", "return round(color * levels) / levels;"}},
         {"toon", "render_toon"}},
        {"no_specular_guard", "phong", {{"n_dot_l > 0.0 ? ks", "true ? ks"}}, {"phong_light_behind"}},
        {"attenuation_without_min", "phong", {{"1.0 - min(distance / d_att, 1.0)", "1.0 - distance / d_att"}}, {"attenuation"}},
        // env_mapping (the contract's conventions: the direction from the eye, normals of any
        // length and side, total internal reflection, the skybox's point and its w)
        {"builtin_reflect_on_raw_vectors", "env_mapping",
         {{"return normalize(i - 2.0 * dot(n, i) * n);", "return reflect(I, N);"}}, {"reflect_not_normalised"}},
        {"reflection_the_phong_way", "env_mapping",
         {{"return normalize(i - 2.0 * dot(n, i) * n);", "return normalize(2.0 * dot(n, i) * n - i);"}},
         {"reflect_basic", "reflect_grazing", "render_mirror_sphere"}},
        {"no_normal_facing_the_eye", "env_mapping", {{"    if (dot(n, i) > 0.0)\n        n = -n;\n", ""}},
         {"refract_normal_away"}},
        {"no_total_internal_reflection", "env_mapping", {{"    if (k < 0.0)\n        return vec3(0.0);\n", ""}},
         {"refract_total_internal"}},
        {"eta_upside_down", "env_mapping", {{"float c = -dot(n, i);", "float c = -dot(n, i);\n    eta = 1.0 / eta;"}},
         {"refract_basic", "refract_total_internal", "render_glass_sphere"}},
        {"skybox_point_as_a_direction", "env_mapping",
         {{"inverse_view_projection * vec4(ndc, 1.0, 1.0)", "inverse_view_projection * vec4(ndc, 1.0, 0.0)"}},
         {"skybox_direction", "render_skybox"}},
    };
}

INSTANTIATE_TEST_SUITE_P(KnownWrong, Calibration, ::testing::ValuesIn(mistakes()),
                         [](const ::testing::TestParamInfo<Mistake>& info) { return info.param.name; });

// The other side of the evidence: rewrites that change the arithmetic, not the result, keep
// full marks on every test (renders included), as does a different driver.
struct Rewrite {
    std::string name, exercise;
    std::vector<Replacement> changes;
};

void PrintTo(const Rewrite& rewrite, std::ostream* out) { *out << rewrite.name; }

class Equivalent : public ::testing::TestWithParam<Rewrite> {};

TEST_P(Equivalent, KeepsFullMarks)
{
    Rewrite const& rewrite = GetParam();
    for (std::string const seed : {"", "mallory"}) {
        nlohmann::json const report =
            grade_mutant(rewrite.exercise, rewrite.changes, "",
                         seed.empty() ? std::vector<std::string>{} : std::vector<std::string>{"--seed", seed});
        auto const& exercise = exercise_of(report, rewrite.exercise);
        EXPECT_EQ(exercise["score"], exercise["max_score"]) << "seed \"" << seed << "\"";
        for (auto const& t : exercise["tests"])
            EXPECT_EQ(t["status"], "passed") << t["name"] << " (seed \"" << seed << "\"): " << t["output"];
    }
}

INSTANTIATE_TEST_SUITE_P(
    CorrectRewrites, Equivalent,
    ::testing::Values(
        Rewrite{"glsl_reflect", "phong", {{"vec3 u_r = 2.0 * n_dot_l * N - L;", "vec3 u_r = reflect(-L, N);"}}},
        Rewrite{"power_through_exp2_and_log2", "phong",
                {{"pow(max(dot(u_r, V), 0.0), shininess)", "exp2(shininess * log2(max(dot(u_r, V), 1e-30)))"}}},
        Rewrite{"clamp_and_mix", "phong",
                {{"max(n_dot_l, 0.0)", "clamp(n_dot_l, 0.0, 1.0)"},
                 {"return (1.0 - gamma) * color + gamma * fog_color;", "return mix(color, fog_color, gamma);"}}},
        Rewrite{"normals_normalised_again", "phong", {{"float n_dot_l = dot(N, L);", "N = normalize(N);\n    float n_dot_l = dot(N, normalize(L));"}}},
        Rewrite{"glsl_reflect_and_refract", "env_mapping",
                {{"return normalize(i - 2.0 * dot(n, i) * n);", "return reflect(i, n);"},
                 {"return normalize(eta * i + (eta * c - sqrt(k)) * n);", "return refract(i, n, eta);"}}},
        Rewrite{"faceforward", "env_mapping", {{"    if (dot(n, i) > 0.0)\n        n = -n;\n", "    n = faceforward(n, i, n);\n"}}},
        Rewrite{"skybox_without_w", "env_mapping",  // w > 0 at the far plane: only the length changes
                {{"return normalize(p.xyz / p.w);", "return normalize(p.xyz);"}}}),
    [](const ::testing::TestParamInfo<Rewrite>& info) { return info.param.name; });

TEST(Calibration, AnotherDriverKeepsFullMarksOnTheRenders)
{
    // softpipe, Mesa's other software rasterizer, differs from llvmpipe on edge pixels, texture
    // filtering and interpolation: every exercise that renders keeps full marks on it
    std::vector<std::string> arguments = {"grade", "--source", (repository() / "solutions").string()};
    for (ExerciseSpec const& exercise : catalog())
        if (exercise.renders)
            arguments.insert(arguments.end(), {"--exercise", exercise.name});
    GraderRun const run = run_grader(arguments, {"GALLIUM_DRIVER=softpipe"});
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(exercise_of(run.report, "phong")["graphics"]["renderer"].get<std::string>().find("softpipe"), std::string::npos);
    for (auto const& e : run.report["exercises"])
        EXPECT_EQ(e["score"], e["max_score"]) << e["name"] << ":\n" << run.output;
}

}  // namespace
}  // namespace grader::testing
