#include "variation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace grader::cases {

namespace {
char const* const axis_names[] = {"x", "y", "z"};

glm::mat3 half_turn_about(int axis)
{
    glm::mat3 q(-1.0f);
    q[axis][axis] = 1;
    return q;
}
}  // namespace

glm::mat4 Turn::operator()(const glm::mat4& m) const
{
    glm::mat4 const Q(q);  // q, and 1 for w
    return Q * m * glm::transpose(Q);
}

Turn half_turn(Draw& draw)
{
    int const axis = draw.integer(0, 2);
    return {half_turn_about(axis), std::string("turned half a turn about ") + axis_names[axis]};
}

Turn axes_turn(Draw& draw)
{
    Turn const half = half_turn(draw);
    glm::mat3 const cycle(0, 1, 0, 0, 0, 1, 1, 0, 0);  // columns: x to y, y to z, z to x
    bool const twice = draw.integer(0, 1) == 1;
    glm::mat3 const q = twice ? cycle * cycle * half.q : cycle * half.q;
    return {q, half.text + ", then x, y, z sent to " + (twice ? "z, x, y" : "y, z, x")};
}

glm::ivec2 drawn_shift(Draw& draw, int reach)
{
    for (;;) {
        glm::ivec2 const shift{draw.integer(-reach, reach), draw.integer(-reach, reach)};
        if (shift != glm::ivec2(0))
            return shift;
    }
}

std::string moved(const std::string& label, const std::string& how)
{
    return label + " (" + how + " for you)";
}

glm::vec3 tilted(glm::vec3 v, glm::vec3 n, float max_degrees, Draw& draw)
{
    glm::vec3 const across = glm::cross(v, glm::vec3{draw.uniform(-1, 1), draw.uniform(-1, 1), draw.uniform(-1, 1)});
    float const angle = float(draw.uniform(-1, 1));
    if (glm::length(v) == 0 || glm::length(n) == 0 || glm::length(across) < 1e-3f * glm::length(v))
        return v;
    float const from_normal = glm::degrees(std::acos(std::min(1.0f, std::abs(glm::dot(glm::normalize(v), glm::normalize(n))))));
    float const reach = std::min({max_degrees, (90 - from_normal) / 3, from_normal / 3});
    return reach > 0 ? turned(v, glm::vec3(0), across, angle * reach) : v;
}

std::vector<unsigned> drawn_renumbering(std::size_t n, Draw& draw)
{
    std::vector<unsigned> order(n);
    std::iota(order.begin(), order.end(), 0u);
    if (n < 2)
        return order;
    for (;;) {
        for (std::size_t k = n - 1; k > 0; --k)  // Fisher-Yates
            std::swap(order[k], order[std::size_t(draw.integer(0, int(k)))]);
        for (std::size_t k = 0; k < n; ++k)
            if (order[k] != k)
                return order;
    }
}

}  // namespace grader::cases
