// The phong exercise's tests, shared by the test program and the judge: GLSL unit tests (the
// student's functions called on the GPU for a table of arguments) and renders.
#pragma once

#include "cases/case_codec.hpp"

#include "scenes/scene.hpp"

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace grader::cases::phong {

enum class Function { phong, attenuation, fog, toon };

// The arguments of one call; each function reads its own.
struct Case {
    std::string label;
    glm::vec3 N{0, 0, 1}, L{0, 0, 1}, V{0, 0, 1}, light_color{1.0f}, albedo{1.0f};
    float ka = 0, kd = 0, ks = 0, shininess = 1;
    float distance = 0, limit = 1;  // attenuation: d_att; fog: d_fog
    glm::vec3 color{0.0f}, fog_color{0.0f};
    float levels = 1;
};

struct UnitTest {
    std::string name;
    Function function;
    std::vector<Case> cases;
};

struct RenderTest {
    std::string name;
    std::string shows;  // what the scene is there to show
    Scene scene;
};

const std::vector<UnitTest>& unit_tests();
const std::vector<RenderTest>& render_tests();
std::vector<std::string> test_names();  // unit tests, then renders

// The unit tests' inputs as data, without the labels (for the tests of the harness: a GLSL exercise's
// program is the harness's own, and draws its cases from the seed).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Case, N, L, V, light_color, albedo, ka, kd, ks, shininess, distance, limit, color, fog_color, levels)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(UnitTest, name, function, cases)

}  // namespace grader::cases::phong
