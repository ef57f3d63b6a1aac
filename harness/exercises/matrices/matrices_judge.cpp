#include "judge/verdict.hpp"

#include "cases/find_test.hpp"
#include "exercises/matrices/matrices_cases.hpp"
#include "judge/show.hpp"

#include <fmt/format.h>

#include <cmath>

namespace grader {

namespace {

using namespace cases::matrices;
using glm::mat3;
using glm::mat4;
using glm::vec3;
using glm::vec4;

std::string call(Function function, Case const& c)
{
    switch (function) {
    case Function::translation: return "translation(t=" + show(c.t) + ")";
    case Function::scaling: return "scaling(s=" + show(c.s) + ")";
    case Function::rotation: return "rotation(axis=" + show(c.axis) + ", angle=" + show(c.angle) + ")";
    case Function::model_matrix: return "model_matrix(t=" + show(c.t) + ", R=..., s=" + show(c.s) + ")";
    case Function::perspective:
        return fmt::format("perspective(fov={}, aspect={}, z_near={}, z_far={})", show(c.fov), show(c.aspect),
                           show(c.z_near), show(c.z_far));
    case Function::camera_matrix:
        return "camera_matrix(eye=" + show(c.eye) + ", target=" + show(c.target) + ", up=" + show(c.up) + ")";
    case Function::view_matrix: return "view_matrix(camera)";
    case Function::normal_matrix: return "normal_matrix(model)";
    case Function::to_ndc: return "to_ndc(m, p=" + show(c.p) + ")";
    }
    return "";
}

std::string header(int k, Case const& c, Function function)
{
    return fmt::format("case {} ({}): {}\n", k, c.label, call(function, c));
}

// The frustum's 8 corners must land on the corners of the NDC cube.
std::optional<std::string> check_frustum(const mat4& m, Case const& c, double tolerance)
{
    float const half_near = c.z_near * std::tan(c.fov / 2), half_far = c.z_far * std::tan(c.fov / 2);
    for (int k = 0; k < 8; ++k) {
        float const sx = k & 1 ? 1.0f : -1.0f, sy = k & 2 ? 1.0f : -1.0f;
        bool const far = k & 4;
        float const half = far ? half_far : half_near, z = far ? -c.z_far : -c.z_near;
        vec3 const corner(sx * half, sy * half / c.aspect, z), expected(sx, sy, far ? 1.0f : -1.0f);
        vec4 const q = m * vec4(corner, 1.0f);
        vec3 const ndc = vec3(q) / q.w;
        if (!close(ndc, expected, tolerance))
            return fmt::format("    the {} frustum corner {} lands at {}, expected {}{}\n", far ? "far" : "near",
                               show(corner), show(ndc), show(expected),
                               close(ndc.z, expected.z, tolerance)
                                   ? " (its depth is right: x and y come from fov and aspect, as in the test perspective)"
                                   : "");
    }
    return std::nullopt;
}

// Any right-handed orthonormal frame with back = normalize(eye - target) and eye as position.
std::optional<std::string> check_camera_frame(const mat4& m, Case const& c, double tolerance)
{
    vec3 const right(m[0]), up(m[1]), back(m[2]);
    vec3 const expected_back = glm::normalize(c.eye - c.target);
    if (!close(back, expected_back, tolerance))
        return "    back (column 2) is " + show(back) + ", expected normalize(eye - target) = " + show(expected_back) + "\n";
    if (!close(vec3(m[3]), c.eye, tolerance) || m[3][3] != 1.0f)
        return "    column 3 is " + show(vec4(m[3])) + ", expected (eye, 1)\n";
    if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0)
        return "    the last row must be (0, 0, 0, 1)\n";
    for (auto [name, v] : {std::pair{"right", right}, std::pair{"up", up}})
        if (!close(glm::length(v), 1.0f, tolerance))
            return fmt::format("    {} has length {}, expected 1\n", name, show(glm::length(v)));
    if (!close(glm::dot(right, up), 0, tolerance) || !close(glm::dot(right, back), 0, tolerance) ||
        !close(glm::dot(up, back), 0, tolerance))
        return "    the columns right, up, back are not orthogonal\n";
    if (!close(glm::cross(right, up), back, tolerance))
        return "    the frame is left-handed: cross(right, up) must equal back\n";
    return std::nullopt;
}

// A 24-bit depth buffer's resolution at the far plane, for the student's matrix: window depth
// d = (z_ndc + 1) / 2 with z_ndc = -m22 - m32 / z, so dd/dz = m32 / (2 z^2).
std::string depth_resolution(const mat4& m, Case const& c)
{
    double const slope = std::abs(double(m[3][2])) / (2.0 * double(c.z_far) * c.z_far);
    if (!(slope > 0))
        return "";
    return fmt::format("    z_near {:g}: depths {:.3g} apart are the same in a 24-bit buffer at z_far = {:g}\n",
                       c.z_near, std::ldexp(1.0, -24) / slope, c.z_far);
}

}  // namespace

Verdict judge_matrices(const JudgeInput& input)
{
    Test const& test = cases::find_test(tests(), input.test);
    double const tolerance = input.tolerance_or(1e-5);
    std::string report;

    Verdict verdict = judge_each_case(input, int(test.cases.size()), [&](int k, const json& s, const json& r) -> std::optional<std::string> {
        Case const& c = test.cases[k];
        std::string const head = header(k, c, test.function);
        if (test.function == Function::to_ndc) {
            vec3 const got = decode_vec<3, float>(s), expected = decode_vec<3, float>(r);
            if (close(got, expected, tolerance))
                return std::nullopt;
            return head + "    expected " + show(expected) + "\n    got      " + show(got);
        }
        if (test.function == Function::normal_matrix) {
            mat3 const got = decode_mat<3, 3>(s), expected = decode_mat<3, 3>(r);
            if (close(got, expected, tolerance))
                return std::nullopt;
            return head + "    expected\n" + show(expected, "      ") + "    got\n" + show(got, "      ");
        }
        mat4 const got = decode_mat<4, 4>(s), expected = decode_mat<4, 4>(r);
        if (input.test == "frustum_corners") {
            auto const problem = check_frustum(got, c, std::max(tolerance, 1e-4));
            return problem ? std::optional(head + *problem + "    your matrix:\n" + show(got, "      ")) : std::nullopt;
        }
        if (input.test == "camera_up_parallel") {
            auto const problem = check_camera_frame(got, c, std::max(tolerance, 1e-4));
            return problem ? std::optional(head + *problem + "    your matrix:\n" + show(got, "      ")) : std::nullopt;
        }
        if (input.test == "depth_precision") {  // the depth rows alone: x and y are the test perspective's
            report += depth_resolution(got, c);
            bool depth_rows_close = true;
            for (int column = 0; column < 4; ++column)
                for (int row : {2, 3})
                    depth_rows_close = depth_rows_close && close(got[column][row], expected[column][row], tolerance);
            if (depth_rows_close)
                return std::nullopt;
            return head + "    the depth rows (z and w: this test reads only them) are wrong\n    expected\n" +
                   show(expected, "      ") + "    got\n" + show(got, "      ");
        }
        if (test.function == Function::view_matrix && close(got, expected, tolerance) &&
            !close(got * c.m, mat4(1.0f), std::max(tolerance, 1e-4)))
            return head + "    view * camera is not the identity\n";
        if (close(got, expected, tolerance))
            return std::nullopt;
        return head + "    expected\n" + show(expected, "      ") + "    got\n" + show(got, "      ");
    });
    if (!report.empty())
        verdict.output += (verdict.passed ? "\n" : "") + std::string("depth precision of your matrices:\n") + report;
    return verdict;
}

}  // namespace grader
