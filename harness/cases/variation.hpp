// How a seed moves the fixed cases of a test (cases/seed.hpp, tests_for_seed): by a symmetry that
// keeps what each case is there to test (a degenerate triangle stays degenerate, a light behind
// the surface stays behind, a line stays in its octant) and changes its inputs and its answer, so
// that answers hard-coded for the public cases, or replayed from the public observations, fail.
// The reference is run again on the moved cases, so nothing here needs to know the answers.
#pragma once

#include "cases/seed.hpp"
#include "scenes/turned.hpp"

#include <glm/glm.hpp>

#include <string>
#include <utility>
#include <vector>

namespace grader::cases {

// A rotation that maps the coordinate axes onto the axes (a signed permutation of determinant 1).
// Exact in floating point: every coordinate of q * v is one coordinate of v, its sign changed or
// not. A half turn about an axis keeps even the order of the sums in a dot or a cross product, so
// the same arithmetic gives the same magnitudes, bit for bit; a turn that also permutes the axes
// changes the order of those sums (a rounding may differ).
struct Turn {
    glm::mat3 q{1.0f};
    std::string text;  // "turned half a turn about y"

    glm::vec3 operator()(glm::vec3 v) const { return q * v; }
    glm::vec3 back(glm::vec3 v) const { return glm::transpose(q) * v; }  // the inverse turn
    glm::mat3 operator()(const glm::mat3& m) const { return q * m * glm::transpose(q); }  // a map of vectors, turned
    glm::mat4 operator()(const glm::mat4& m) const;  // a map of points (x, y, z, 1), turned
};

Turn half_turn(Draw& draw);  // about x, y or z
Turn axes_turn(Draw& draw);  // a half turn, then the axes cycled (x to y to z) once or twice: no axis stays

// A translation of the pixel grid, each coordinate in [-reach, reach], never (0, 0).
glm::ivec2 drawn_shift(Draw& draw, int reach);

// The label of a moved case: "at a (turned half a turn about y for you)".
std::string moved(const std::string& label, const std::string& how);

// The cases in a drawn cyclic order other than their own (when there are two or more): for the
// answers a symmetry cannot change (a yes or no), replayed in the public order they are wrong.
template <class Case>
void rotate_cases(std::vector<Case>& cases, Draw& draw)
{
    if (cases.size() < 2)
        return;
    std::size_t const by = 1 + std::size_t(draw.integer(0, int(cases.size()) - 2));
    std::vector<Case> rotated;
    for (std::size_t k = 0; k < cases.size(); ++k)
        rotated.push_back(std::move(cases[(k + by) % cases.size()]));
    cases = std::move(rotated);
}

// least to most, one way or the other: a render's move is never so small that its image stays the
// public one (red team 13: a view turned by almost nothing changed 0.44 % of a render's pixels)
inline float either_way(Draw& draw, double least, double most)
{
    double const amount = draw.uniform(least, most);
    return float(draw.integer(0, 1) ? amount : -amount);
}

// A render of the C++ exercises (a MeshView: eye, target, up, light), moved: the eye turned about
// the up axis through the target by 4 to 15 degrees, raised or lowered by 3 to 8 and brought 4 to
// 12 % nearer or further (a turn about the up axis alone leaves a cylinder's, a torus's or a
// sphere's checker much as it was, and two students' scenes alike: red team 14), the light turned
// by 10 to 40.
template <class View>
void turn_view(View& view, Draw& draw)
{
    view.eye = turned(view.eye, view.target, view.up, either_way(draw, 4, 15));
    glm::vec3 const across = glm::cross(view.eye - view.target, view.up);
    if (glm::length(across) > 0)
        view.eye = turned(view.eye, view.target, glm::normalize(across), either_way(draw, 3, 8));
    view.eye = view.target + (view.eye - view.target) * (1 + either_way(draw, 0.04, 0.12));
    view.light = turned(view.light, view.target, view.up, either_way(draw, 10, 40));
}

// v tilted by a drawn angle about a drawn axis across it: at most max_degrees, and a third of its
// angle to the plane across n and to n's line, so that it keeps its side of both (a light behind a
// surface stays behind, a ray on its side of the critical angle). A zero v or n stays as it is.
glm::vec3 tilted(glm::vec3 v, glm::vec3 n, float max_degrees, Draw& draw);

// A drawn order of n things, other than 0, 1, ... n - 1 when n > 1: new_index[old].
std::vector<unsigned> drawn_renumbering(std::size_t n, Draw& draw);

}  // namespace grader::cases
