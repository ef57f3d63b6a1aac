// The env_mapping exercise's tests, shared by the test program and the judge: GLSL unit tests
// (the student's functions called on the GPU for a table of arguments) and renders in a cube map
// the harness makes (env_mapping_environment.hpp).
#pragma once

#include "cases/case_codec.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace grader::cases::env_mapping {

enum class Function { reflected = 0, refracted = 1, skybox = 2 };

// The arguments of one call; each function reads its own.
struct Case {
    std::string label;
    glm::vec3 I{0, 0, -1}, N{0, 0, 1};
    float eta = 1;
    glm::vec2 ndc{0};
    glm::mat4 inverse_view_projection{1.0f};
};

struct UnitTest {
    std::string name;
    Function function;
    std::vector<Case> cases;
};

enum class Scene { skybox, mirror_sphere, glass_sphere };

struct RenderTest {
    std::string name;
    std::string shows;  // what the scene is there to show
    Scene scene;
    glm::vec3 eye, target;
    float eta = 1;      // the glass sphere's, air into glass
    int width = 64, height = 64;
    float field_of_view = 60;  // degrees, vertical
};

const std::vector<UnitTest>& unit_tests();
const std::vector<RenderTest>& render_tests();
std::vector<std::string> test_names();  // unit tests, then renders

// inverse(projection * view_rotation) for an eye looking from `eye` at `target`, y up.
glm::mat4 inverse_view_projection(glm::vec3 eye, glm::vec3 target, float field_of_view, float aspect);

// The unit tests' inputs as data, without the labels (for the tests of the harness: a GLSL exercise's
// program is the harness's own, and draws its cases from the seed).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Case, I, N, eta, ndc, inverse_view_projection)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(UnitTest, name, function, cases)

}  // namespace grader::cases::env_mapping
