#include "matrices_cases.hpp"

#include "cases/seed.hpp"
#include "cases/variation.hpp"

#include <cmath>

namespace grader::cases::matrices {

namespace {

using glm::mat3;
using glm::mat4;
using glm::vec3;

float const pi = 3.14159265358979f;
float radians(float degrees) { return degrees * pi / 180.0f; }

// rotations built here without the student's code (Rodrigues)
mat3 rotation3(vec3 axis, float angle)
{
    vec3 const u = glm::normalize(axis);
    float const c = std::cos(angle), s = std::sin(angle);
    mat3 const cross_u(0, u.z, -u.y, -u.z, 0, u.x, u.y, -u.x, 0);
    mat3 const outer_u(u.x * u, u.y * u, u.z * u);
    return c * mat3(1.0f) + s * cross_u + (1 - c) * outer_u;
}

mat4 frame(mat3 rotation, vec3 position)
{
    mat4 m(rotation);
    m[3] = glm::vec4(position, 1);
    return m;
}

Case translation(std::string label, vec3 t)
{
    Case c{std::move(label)};
    c.t = t;
    return c;
}
Case scaling(std::string label, vec3 s) { Case c{std::move(label)}; c.s = s; return c; }
Case rotation(std::string label, vec3 axis, float angle)
{
    Case c{std::move(label)};
    c.axis = axis;
    c.angle = angle;
    return c;
}
Case model(std::string label, vec3 t, mat3 R, vec3 s)
{
    Case c{std::move(label)};
    c.t = t;
    c.R = R;
    c.s = s;
    return c;
}
Case projection(std::string label, float fov, float aspect, float z_near, float z_far)
{
    Case c{std::move(label)};
    c.fov = fov;
    c.aspect = aspect;
    c.z_near = z_near;
    c.z_far = z_far;
    return c;
}
Case camera(std::string label, vec3 eye, vec3 target, vec3 up)
{
    Case c{std::move(label)};
    c.eye = eye;
    c.target = target;
    c.up = up;
    return c;
}
Case matrix(std::string label, mat4 m, vec3 p = vec3(0.0f))
{
    Case c{std::move(label)};
    c.m = m;
    c.p = p;
    return c;
}

std::vector<Case> projections()
{
    return {projection("fov 90 degrees, square", radians(90), 1, 0.1f, 100),
            projection("fov 60 degrees, aspect 16:9", radians(60), 16.0f / 9, 1, 50),
            projection("fov 45 degrees, portrait 3:4", radians(45), 0.75f, 0.5f, 10)};
}

// Drawn for each student (cases/seed.hpp): a translation in [-5, 5]^3, a rotation about any
// axis by up to half a turn either way, scale factors from 0.5 to 3.
std::vector<Case> drawn_models()
{
    Draw draw("matrices.model_matrix");
    auto const in = [&](double low, double high) { return float(draw.uniform(low, high)); };
    std::vector<Case> cases;
    for (int k = 0; k < 2; ++k) {
        vec3 const t{in(-5, 5), in(-5, 5), in(-5, 5)};
        vec3 const axis{in(-1, 1), in(-1, 1), in(0.2, 1)};
        float const angle = in(-pi, pi);
        vec3 const s{in(0.5, 3), in(0.5, 3), in(0.5, 3)};
        cases.push_back(model("drawn for you", t, rotation3(axis, angle), s));
    }
    return cases;
}

std::vector<Test> make_tests()
{
    mat3 const tilt = rotation3({1, 2, 3}, 0.7f);
    mat4 const projection_matrix = [] {
        mat4 m(0.0f);  // the notes' Proj for fov 90 degrees, aspect 1, z in [-1, -10]
        m[0][0] = 1;
        m[1][1] = 1;
        m[2][2] = -11.0f / 9;
        m[3][2] = -20.0f / 9;
        m[2][3] = -1;
        return m;
    }();
    mat4 affine = frame(tilt, {1, -2, 3});
    affine[1][0] += 0.5f;  // a shear

    return {
        {"translation", Function::translation, {translation("positive", {1, 2, 3}), translation("mixed signs", {-4, 0.5f, 10})}},
        {"scaling", Function::scaling,
         {scaling("non-uniform", {2, 3, 4}), scaling("negative and fractional", {-1, 1, 0.5f})}},
        {"rotation_axes", Function::rotation,
         {rotation("90 degrees about x", {1, 0, 0}, radians(90)), rotation("90 degrees about y", {0, 1, 0}, radians(90)),
          rotation("90 degrees about z", {0, 0, 1}, radians(90)), rotation("30 degrees about z", {0, 0, 1}, radians(30))}},
        {"rotation_any_axis", Function::rotation,
         {rotation("60 degrees about (1,1,0)", {1, 1, 0}, radians(60)),
          rotation("45 degrees about a non-unit axis", {0, 0, 5}, radians(45)),
          rotation("2 radians about (1,2,3)", {1, 2, 3}, 2.0f),
          rotation("negative angle", {-1, 0, 0}, -0.5f)}},
        {"model_matrix", Function::model_matrix,
         {model("translation and scaling", {1, 2, 3}, mat3(1.0f), {2, 2, 2}),
          model("all three, non-uniform scaling", {-1, 0.5f, 4}, tilt, {1, 2, 3}),
          model("a rotation of 90 degrees about z", {0, 0, 0}, rotation3({0, 0, 1}, radians(90)), {3, 1, 1})}},
        {"perspective", Function::perspective, projections()},
        {"frustum_corners", Function::perspective, projections()},
        {"camera_matrix", Function::camera_matrix,
         {camera("looking down -z", {0, 0, 5}, {0, 0, 0}, {0, 1, 0}),
          camera("oblique", {3, 2, 1}, {0, 1, -1}, {0, 1, 0}),
          camera("up neither unit nor orthogonal", {-2, 1, 4}, {1, 0, 0}, {0, 3, 1})}},
        {"camera_up_parallel", Function::camera_matrix,
         {camera("looking straight down", {0, 5, 0}, {0, 0, 0}, {0, 1, 0}),
          camera("looking straight up", {0, -3, 0}, {0, 0, 0}, {0, 1, 0}),
          camera("up along the view direction", {2, 2, 2}, {0, 0, 0}, {1, 1, 1})}},
        {"view_matrix", Function::view_matrix,
         {matrix("camera at (0,0,5)", frame(mat3(1.0f), {0, 0, 5})),
          matrix("rotated camera", frame(tilt, {3, -1, 2})),
          matrix("camera rotated 90 degrees about y", frame(rotation3({0, 1, 0}, radians(90)), {-4, 0, 1}))}},
        {"normal_matrix", Function::normal_matrix,
         {matrix("non-uniform scaling", mat4(glm::mat3(1, 0, 0, 0, 2, 0, 0, 0, 4))),
          matrix("negative scaling", mat4(glm::mat3(-1, 0, 0, 0, 2, 0, 0, 0, 1))),
          matrix("rotation and translation", frame(tilt, {5, 6, 7})),
          matrix("a general affine map with shear", affine)}},
        {"to_ndc", Function::to_ndc,
         {matrix("a point on the near plane", projection_matrix, {0.5f, -0.25f, -1}),
          matrix("a point halfway", projection_matrix, {2, 1, -5}),
          matrix("an affine map (w = 1)", affine, {1, 2, 3}),
          matrix("w close to 0", projection_matrix, {0.5f, 0.5f, -1e-4f})}},
        {"depth_precision", Function::perspective,
         {projection("z_near 1e-2", radians(60), 1, 1e-2f, 1000), projection("z_near 1e-4", radians(60), 1, 1e-4f, 1000),
          projection("z_near 1e-6", radians(60), 1, 1e-6f, 1000)}},
    };
}

// Drawn changes of a case's numbers that keep what it is there for and change its answer beyond
// what a rotation of the public answer gives (red team 8 mapped those back): each number that is
// not 0 times a drawn 0.8 to 1.25 (signs and zeros kept: an axis stays an axis, a diagonal map
// diagonal), a rotation composed with a drawn one.
struct Jitter {
    Draw& draw;
    float factor() { return float(draw.uniform(0.8, 1.25)); }
    vec3 operator()(vec3 v) { return v * vec3{factor(), factor(), factor()}; }
    mat3 rotation(const mat3& r) { return r * rotation3({draw.uniform(-1, 1), draw.uniform(-1, 1), 1}, float(draw.uniform(0.1, 0.5))); }
    // a map's 3x3 part: a rotation stays one; any other map, its entries but 0 moved
    mat4 map(mat4 m)
    {
        mat3 const linear(m);
        bool const rigid = glm::length(glm::vec3(glm::transpose(linear) * linear * vec3(1, 2, 3) - vec3(1, 2, 3))) < 1e-4f;
        mat3 const moved_linear = rigid ? rotation(linear) : mat3((*this)(linear[0]), (*this)(linear[1]), (*this)(linear[2]));
        for (int c = 0; c < 3; ++c)
            m[c] = glm::vec4(moved_linear[c], m[c][3]);
        m[3] = glm::vec4((*this)(vec3(m[3])), m[3][3]);
        return m;
    }
};

// The numbers of a case moved (Jitter) by what each function is there to test: a rotation about
// an axis keeps its axis, a camera whose up is parallel to its view keeps it parallel (its eye
// moves along the view), a projection's fov, aspect, z_near and z_far move on their own, a point
// on the near plane stays on it.
void jitter(Case& c, Function function, const std::string& test, Draw& draw)
{
    Jitter j{draw};
    switch (function) {
    case Function::translation: c.t = j(c.t); break;
    case Function::scaling: c.s = j(c.s); break;
    case Function::rotation:
        c.angle *= j.factor();
        if (test != "rotation_axes")
            c.axis = j(c.axis) + vec3{draw.uniform(-0.2, 0.2), draw.uniform(-0.2, 0.2), draw.uniform(-0.2, 0.2)} * glm::length(c.axis);
        break;
    case Function::model_matrix: c.t = j(c.t), c.s = j(c.s), c.R = j.rotation(c.R); break;
    case Function::perspective:
        c.fov *= j.factor(), c.aspect *= j.factor(), c.z_near *= j.factor(), c.z_far *= j.factor();
        break;
    case Function::camera_matrix:
        if (test == "camera_up_parallel") {
            c.eye = c.target + j.factor() * (c.eye - c.target);
            c.up *= j.factor();
        } else {
            c.eye = j(c.eye), c.target = j(c.target), c.up = j(c.up);
        }
        break;
    case Function::view_matrix:
    case Function::normal_matrix: c.m = j.map(c.m); break;
    case Function::to_ndc:
        c.p = vec3(j.factor() * c.p.x, j.factor() * c.p.y, c.p.z);
        if (c.m[2][3] == 0)  // an affine map; a projection keeps its near and far planes
            c.m = j.map(c.m);
        else
            c.m[0][0] *= j.factor(), c.m[1][1] *= j.factor();
        break;
    }
}

// Under a seed: every case's numbers moved (jitter), then its vectors, points and maps turned by a
// rotation that sends the axes to one another and leaves none in place (a camera looking straight
// down then looks along another axis, an up still parallel to the view stays parallel), its scale
// factors permuted the same way.
void move(Test& test, Draw& draw)
{
    Turn const turn = axes_turn(draw);
    glm::mat3 const unsigned_q(glm::abs(turn.q[0]), glm::abs(turn.q[1]), glm::abs(turn.q[2]));  // the axes permuted
    for (Case& c : test.cases) {
        jitter(c, test.function, test.name, draw);
        if (test.function == Function::perspective) {
            c.label = moved(c.label, "fov, aspect, z_near and z_far each changed");
            continue;
        }
        c.t = turn(c.t);
        c.s = unsigned_q * c.s;
        c.axis = turn(c.axis);
        c.R = turn(c.R);
        c.eye = turn(c.eye), c.target = turn(c.target), c.up = turn(c.up);
        c.m = turn(c.m);
        c.p = turn(c.p);
        c.label = moved(c.label, "its numbers changed, " + turn.text);
    }
}

}  // namespace


const std::vector<Test>& tests()
{
    return tests_for_seed<Test>("matrices", make_tests, move, "model_matrix", &Test::cases, drawn_models);
}

}  // namespace grader::cases::matrices
