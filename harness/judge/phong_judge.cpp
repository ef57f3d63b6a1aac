#include "judges.hpp"

#include "cases/phong_cases.hpp"
#include "show.hpp"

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

Verdict judge_render(const RenderTest& test, const JudgeInput& input)
{
    auto const student = input.student.find(0), reference = input.reference.find(0);
    if (reference == input.reference.end())
        return {false, "the reference image is missing: run `grader references`"};
    if (student == input.student.end())
        return {false, "no image was observed"};
    RenderOutcome render;
    try {
        render.student = decode_image(student->second);
    } catch (DecodeError const& e) {
        return {false, std::string("the test program's image is unreadable: ") + e.what()};
    }
    render.reference = decode_image(reference->second);
    render.comparison = compare_images(render.student, render.reference, input.image_tolerance);
    ImageComparison const& c = render.comparison;
    double const score = c.score;

    std::string output = fmt::format("{} ({}): {}\n", test.scene.describe(), test.name, test.shows);
    if (!c.same_size)
        output += fmt::format("the image is {}x{}, the reference {}x{}\n", render.student.width, render.student.height,
                              render.reference.width, render.reference.height);
    else if (c.identical)
        output += "identical to the reference\n";
    else
        output += fmt::format("{:.2f} % of the pixels differ from the reference by more than {}/255 (full marks up to "
                              "{:.2f} %, none from {:.2f} %); largest group {} pixels\n"
                              "error per pixel: mean {:.2f}, RMS {:.2f}, max {} at ({}, {})\n",
                              100 * c.failing_fraction, input.image_tolerance.pixel_threshold,
                              100 * input.image_tolerance.full_marks_below, 100 * input.image_tolerance.zero_marks_above,
                              c.largest_blob, c.mean_error, c.rms_error, c.max_error, c.worst_pixel.x, c.worst_pixel.y);
    return Verdict{score >= 1.0, output, score, std::move(render)};
}

}  // namespace

Verdict judge_phong(const JudgeInput& input)
{
    for (UnitTest const& test : unit_tests())
        if (test.name == input.test)
            return judge_unit_test(test, input);
    for (RenderTest const& test : render_tests())
        if (test.name == input.test)
            return judge_render(test, input);
    throw std::out_of_range("no phong test named " + input.test);
}

}  // namespace grader
