// A triangle mesh as the notes store it (section 3.1): one array per attribute, one
// connectivity shared by all. This header belongs to the harness.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace ex {

struct Mesh {
    std::vector<glm::vec3> position;
    std::vector<glm::vec3> normal;
    std::vector<glm::vec2> uv;
    std::vector<glm::uvec3> connectivity;
};

}  // namespace ex
