#include "matrices_cases.hpp"

#include "cases/case_codec.hpp"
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

// Under a seed: every vector, point and map of a case turned by a rotation that sends the axes to
// one another and leaves none in place (a camera looking straight down then looks along another
// axis, an up still parallel to the view stays parallel), its scale factors permuted the same way;
// a projection's z_near and z_far both multiplied by 2 or 4 (exact: the same frustum's shape).
void move(Test& test, Draw& draw)
{
    Turn const turn = axes_turn(draw);
    glm::mat3 unsigned_q;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            unsigned_q[i][j] = std::abs(turn.q[i][j]);
    float const depth_scale = draw.integer(0, 1) == 1 ? 4.0f : 2.0f;
    for (Case& c : test.cases) {
        if (test.function == Function::perspective) {
            c.z_near *= depth_scale;
            c.z_far *= depth_scale;
            c.label = moved(c.label, "z_near and z_far multiplied by " + std::to_string(int(depth_scale)));
            continue;
        }
        c.t = turn(c.t);
        c.s = unsigned_q * c.s;
        c.axis = turn(c.axis);
        c.R = turn(c.R);
        c.eye = turn(c.eye), c.target = turn(c.target), c.up = turn(c.up);
        c.m = turn(c.m);
        c.p = turn(c.p);
        c.label = moved(c.label, turn.text);
    }
}

}  // namespace

// What a student's program is sent under a seed (cases/sent_cases.hpp): the inputs, not the labels.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Case, t, s, axis, angle, R, fov, aspect, z_near, z_far, eye, target, up, m, p)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Test, name, function, cases)

const std::vector<Test>& tests()
{
    return tests_for_seed<Test>("matrices", make_tests, move, "model_matrix", &Test::cases, drawn_models);
}

}  // namespace grader::cases::matrices
