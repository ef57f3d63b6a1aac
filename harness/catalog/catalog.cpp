#include "catalog.hpp"

#include "cases/barycentric_cases.hpp"
#include "cases/bresenham_cases.hpp"
#include "cases/find_test.hpp"
#include "cases/matrices_cases.hpp"
#include "cases/normals_cases.hpp"
#include "cases/parallax_cases.hpp"
#include "cases/phong_cases.hpp"
#include "cases/tangent_space_cases.hpp"
#include "cases/uv_grid_cases.hpp"
#include "cases/scanline_cases.hpp"

namespace grader {

const std::vector<ExerciseSpec>& catalog()
{
    static std::vector<ExerciseSpec> const exercises = {
        {"barycentric", "Barycentric coordinates (notes 1.4)", {}, cases::test_names(cases::barycentric::tests()),
         Language::cpp, {}, {"inside_points"}},
        {"bresenham", "Bresenham's line (notes 2.3)", {}, cases::test_names(cases::bresenham::tests()), Language::cpp, {},
         {"all_octants"}},
        {"scanline", "Scanline rasterization (notes 2.3, 2.5)", {"bresenham", "barycentric"},
         cases::test_names(cases::scanline::tests()), Language::cpp, {}, {"table_basic"}},
        {"matrices", "Transformation matrices (notes 1.5, 2.2)", {}, cases::test_names(cases::matrices::tests()),
         Language::cpp, {}, {"model_matrix"}},
        {"phong", "Phong shading in GLSL (notes 2.4)", {}, cases::phong::test_names(), Language::glsl, {"phong.glsl"},
         {"phong_all_terms"}},
        {"normals", "Vertex normals and one-rings (notes 3.1)", {}, cases::normals::test_names(), Language::cpp, {},
         {"irregular_mesh"}},
        {"uv_grid", "Parametric surfaces as UV grids (notes 3.1)", {"normals"}, cases::uv_grid::test_names(), Language::cpp,
         {}, {"counts_and_layout"}},
        {"tangent_space", "Tangent space and normal mapping (notes 3.2)", {}, cases::tangent_space::test_names(),
         Language::cpp, {"normal_map.glsl"}, {"triangle_tangent"}},
        {"parallax", "Parallax mapping in GLSL (notes 3.2)", {}, cases::parallax::test_names(), Language::glsl,
         {"parallax.glsl"}, {"parallax_offset"}},
    };
    return exercises;
}

const ExerciseSpec* find_exercise(std::string_view name)
{
    for (ExerciseSpec const& spec : catalog())
        if (spec.name == name)
            return &spec;
    return nullptr;
}

std::string known_exercise_names()
{
    std::string names;
    for (ExerciseSpec const& spec : catalog())
        names += (names.empty() ? "" : ", ") + spec.name;
    return names;
}

}  // namespace grader
