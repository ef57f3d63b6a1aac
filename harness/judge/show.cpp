#include "show.hpp"

#include <fmt/format.h>

namespace grader {

namespace {

// -0 reads as a different answer from 0 and is the same one (every comparison takes them equal)
float unsigned_zero(float x) { return x == 0.0f ? 0.0f : x; }

}  // namespace

std::string show(float x) { return fmt::format("{:.7g}", unsigned_zero(x)); }
std::string show(bool b) { return b ? "true" : "false"; }
std::string show(glm::vec2 v) { return fmt::format("({}, {})", show(v.x), show(v.y)); }
std::string show(glm::vec3 v) { return fmt::format("({}, {}, {})", show(v.x), show(v.y), show(v.z)); }
std::string show(glm::vec4 v) { return fmt::format("({}, {}, {}, {})", show(v.x), show(v.y), show(v.z), show(v.w)); }
std::string show(glm::ivec2 v) { return fmt::format("({}, {})", v.x, v.y); }

namespace {

template <int N>
std::string show_rows(const glm::mat<N, N, float>& m, const std::string& indent)
{
    std::string text;
    for (int row = 0; row < N; ++row) {
        text += indent + "|";
        for (int column = 0; column < N; ++column)
            text += fmt::format(" {:>11.5g}", unsigned_zero(m[column][row]));
        text += " |\n";
    }
    return text;
}

}  // namespace

std::string show(const glm::mat3& m, const std::string& indent) { return show_rows<3>(m, indent); }
std::string show(const glm::mat4& m, const std::string& indent) { return show_rows<4>(m, indent); }

}  // namespace grader
