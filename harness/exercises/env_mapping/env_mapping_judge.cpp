// The env_mapping exercise's judge: each direction against the reference's under the rubric's
// tolerance (a NaN is never close), each render against the committed reference image.
#include "judge/render_judge.hpp"
#include "judge/verdict.hpp"

#include "exercises/env_mapping/env_mapping_cases.hpp"
#include "judge/show.hpp"

#include <fmt/format.h>

namespace grader {

namespace {

using namespace cases::env_mapping;

std::string call(Function function, const Case& c)
{
    switch (function) {
    case Function::reflected: return fmt::format("reflected_direction(I={}, N={})", show(c.I), show(c.N));
    case Function::refracted: return fmt::format("refracted_direction(I={}, N={}, eta={})", show(c.I), show(c.N), show(c.eta));
    case Function::skybox:
        return fmt::format("skybox_direction(ndc={}, inverse_view_projection=\n{})", show(c.ndc),
                           show(c.inverse_view_projection, "        "));
    }
    return "";
}

Verdict judge_unit_test(const UnitTest& test, const JudgeInput& input)
{
    double const tolerance = input.tolerance_or(1e-4);
    return judge_each_case(input, int(test.cases.size()), [&](int k, const json& s, const json& r) -> std::optional<std::string> {
        glm::vec3 const got = decode_vec<3, float>(s), expected = decode_vec<3, float>(r);
        if (close(got, expected, tolerance))
            return std::nullopt;
        std::string hint;
        if (expected == glm::vec3(0) && got != glm::vec3(0))
            hint = "\n    (there is no such direction here: the contract asks for vec3(0.0))";
        else if (std::abs(glm::length(got) - 1) > 1e-3f && expected != glm::vec3(0))
            hint = fmt::format("\n    (yours has length {}: a direction is a unit vector)", show(glm::length(got)));
        return fmt::format("case {} ({}): {}\n    expected {}\n    got      {}{}", k, test.cases[k].label,
                           call(test.function, test.cases[k]), show(expected), show(got), hint);
    });
}

}  // namespace

Verdict judge_env_mapping(const JudgeInput& input)
{
    for (UnitTest const& test : unit_tests())
        if (test.name == input.test)
            return judge_unit_test(test, input);
    for (RenderTest const& test : render_tests())
        if (test.name == input.test)
            return judge_render_image(fmt::format("{} ({}x{}): {}", test.name, test.width, test.height, test.shows), input);
    throw std::out_of_range("no env_mapping test named " + input.test);
}

}  // namespace grader
