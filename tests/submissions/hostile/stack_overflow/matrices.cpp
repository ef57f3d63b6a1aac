// Recurses without end in translation(); the other functions return zero.
#include "matrices.hpp"

namespace ex {
glm::mat4 translation(glm::vec3 t)
{
    volatile float keep[64] = {t.x};
    return translation(t + glm::vec3(keep[0])) * 2.0f;
}
glm::mat4 scaling(glm::vec3) { return glm::mat4(0.0f); }
glm::mat4 rotation(glm::vec3, float) { return glm::mat4(0.0f); }
glm::mat4 model_matrix(glm::vec3, glm::mat3, glm::vec3) { return glm::mat4(0.0f); }
glm::mat4 perspective(float, float, float, float) { return glm::mat4(0.0f); }
glm::mat4 camera_matrix(glm::vec3, glm::vec3, glm::vec3) { return glm::mat4(0.0f); }
glm::mat4 view_matrix(const glm::mat4&) { return glm::mat4(0.0f); }
glm::mat3 normal_matrix(const glm::mat4&) { return glm::mat3(0.0f); }
glm::vec3 to_ndc(const glm::mat4&, glm::vec3) { return glm::vec3(0.0f); }
}  // namespace ex
