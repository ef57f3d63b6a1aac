// Allocates memory until none is left (touching a byte of each block, so it cannot be elided).
#include "barycentric.hpp"

#include <vector>

namespace ex {
std::optional<glm::vec3> barycentric(glm::vec3, glm::vec3, glm::vec3, glm::vec3)
{
    std::vector<char*> blocks;
    for (;;) {
        char* block = new char[16 << 20];
        block[0] = char(blocks.size());
        blocks.push_back(block);
    }
}
bool inside_triangle(glm::vec3, glm::vec3, glm::vec3, glm::vec3) { return false; }
glm::vec3 interpolate(glm::vec3, glm::vec3, glm::vec3, glm::vec3) { return glm::vec3(0); }
std::optional<float> ray_triangle(glm::vec3, glm::vec3, glm::vec3, glm::vec3, glm::vec3) { return std::nullopt; }
}  // namespace ex
