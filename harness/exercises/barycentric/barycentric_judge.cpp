#include "judge/verdict.hpp"

#include "exercises/barycentric/barycentric_cases.hpp"
#include "cases/find_test.hpp"
#include "judge/show.hpp"

namespace grader {

namespace {

using namespace cases::barycentric;

std::string call(Function function, Case const& c)
{
    switch (function) {
    case Function::barycentric:
        return "barycentric(p=" + show(c.p) + ", a=" + show(c.a) + ", b=" + show(c.b) + ", c=" + show(c.c) + ")";
    case Function::inside_triangle:
        return "inside_triangle(p=" + show(c.p) + ", a=" + show(c.a) + ", b=" + show(c.b) + ", c=" + show(c.c) + ")";
    case Function::interpolate:
        return "interpolate(bary=" + show(c.p) + ", v0=" + show(c.a) + ", v1=" + show(c.b) + ", v2=" + show(c.c) + ")";
    case Function::ray_triangle:
        return "ray_triangle(origin=" + show(c.p) + ", dir=" + show(c.dir) + ", a=" + show(c.a) + ", b=" + show(c.b) +
               ", c=" + show(c.c) + ")";
    }
    return "";
}

std::string mismatch(int k, Case const& c, Function function, const std::string& expected, const std::string& got)
{
    return "case " + std::to_string(k) + " (" + c.label + "): " + call(function, c) + "\n    expected " + expected +
           "\n    got      " + got;
}

}  // namespace

Verdict judge_barycentric(const JudgeInput& input)
{
    Test const& test = cases::find_test(tests(), input.test);
    double const tolerance = input.tolerance_or(1e-4);
    auto const vec3_of = [](const json& j) { return decode_vec<3, float>(j); };
    auto const float_of = [](const json& j) { return decode_float(j); };

    return judge_each_case(input, int(test.cases.size()), [&](int k, const json& s, const json& r) -> std::optional<std::string> {
        Case const& c = test.cases[k];
        switch (test.function) {
        case Function::barycentric: {
            auto const got = decode_optional(s, vec3_of), expected = decode_optional(r, vec3_of);
            if (got.has_value() == expected.has_value() && (!got || close(*got, *expected, tolerance)))
                return std::nullopt;
            return mismatch(k, c, test.function, show(expected), show(got));
        }
        case Function::inside_triangle: {
            bool const got = decode_bool(s), expected = decode_bool(r);
            if (got == expected)
                return std::nullopt;
            return mismatch(k, c, test.function, show(expected), show(got));
        }
        case Function::interpolate: {
            glm::vec3 const got = vec3_of(s), expected = vec3_of(r);
            if (close(got, expected, tolerance))
                return std::nullopt;
            return mismatch(k, c, test.function, show(expected), show(got));
        }
        case Function::ray_triangle: {
            auto const got = decode_optional(s, float_of), expected = decode_optional(r, float_of);
            if (got.has_value() == expected.has_value() && (!got || close(*got, *expected, tolerance)))
                return std::nullopt;
            return mismatch(k, c, test.function, show(expected), show(got));
        }
        }
        return std::nullopt;
    });
}

}  // namespace grader
