#include "judge/render_judge.hpp"
#include "judge/verdict.hpp"

#include "exercises/phong/phong_cases.hpp"
#include "judge/show.hpp"

#include <fmt/format.h>

namespace grader {


namespace {

using namespace cases::phong;

std::string call(Function function, Case const& c)
{
    switch (function) {
    case Function::phong:
        return fmt::format("phong(N={}, L={}, V={}, light_color={}, albedo={}, ka={}, kd={}, ks={}, shininess={})", show(c.N),
                           show(c.L), show(c.V), show(c.light_color), show(c.albedo), show(c.ka), show(c.kd), show(c.ks),
                           show(c.shininess));
    case Function::attenuation: return fmt::format("attenuation(distance={}, d_att={})", show(c.distance), show(c.limit));
    case Function::fog:
        return fmt::format("fog(color={}, distance={}, d_fog={}, fog_color={})", show(c.color), show(c.distance),
                           show(c.limit), show(c.fog_color));
    case Function::toon: return fmt::format("toon(color={}, levels={})", show(c.color), show(c.levels));
    }
    return "";
}

Verdict judge_unit_test(const UnitTest& test, const JudgeInput& input)
{
    double const tolerance = input.tolerance_or(1e-4);
    return judge_each_case(input, int(test.cases.size()), [&](int k, const json& s, const json& r) -> std::optional<std::string> {
        Case const& c = test.cases[k];
        std::string got, expected;
        if (test.function == Function::attenuation) {
            float const g = decode_float(s), e = decode_float(r);
            if (close(g, e, tolerance))
                return std::nullopt;
            got = show(g), expected = show(e);
        } else {
            glm::vec3 const g = decode_vec<3, float>(s), e = decode_vec<3, float>(r);
            if (close(g, e, tolerance))
                return std::nullopt;
            got = show(g), expected = show(e);
        }
        return fmt::format("case {} ({}): {}\n    expected {}\n    got      {}", k, c.label, call(test.function, c),
                           expected, got);
    });
}

}  // namespace

Verdict judge_phong(const JudgeInput& input)
{
    for (UnitTest const& test : unit_tests())
        if (test.name == input.test)
            return judge_unit_test(test, input);
    for (RenderTest const& test : render_tests())
        if (test.name == input.test)
            return judge_render_image(test.scene.describe() + " (" + test.name + "): " + test.shows, input);
    throw std::out_of_range("no phong test named " + input.test);
}

}  // namespace grader
