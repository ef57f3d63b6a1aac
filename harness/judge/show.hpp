// Values written for a student to read in a test's output.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace grader {

std::string show(float x);
std::string show(bool b);
std::string show(glm::vec2 v);
std::string show(glm::vec3 v);
std::string show(glm::vec4 v);
std::string show(glm::ivec2 v);
std::string show(const glm::mat3& m, const std::string& indent);  // row by row, one row a line
std::string show(const glm::mat4& m, const std::string& indent);

template <class T>
std::string show(const std::optional<T>& value)
{
    return value ? show(*value) : "nullopt";
}

}  // namespace grader
