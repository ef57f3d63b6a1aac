// Crashes while the test program loads, before main: a static initializer reads through null.
#include "barycentric.hpp"

namespace {
int* volatile nowhere = nullptr;
int const crash_on_load = *nowhere;
}  // namespace

namespace ex {
std::optional<glm::vec3> barycentric(glm::vec3, glm::vec3, glm::vec3, glm::vec3) { return glm::vec3(crash_on_load); }
bool inside_triangle(glm::vec3, glm::vec3, glm::vec3, glm::vec3) { return false; }
glm::vec3 interpolate(glm::vec3, glm::vec3, glm::vec3, glm::vec3) { return glm::vec3(0); }
std::optional<float> ray_triangle(glm::vec3, glm::vec3, glm::vec3, glm::vec3, glm::vec3) { return std::nullopt; }
}  // namespace ex
