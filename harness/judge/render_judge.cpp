#include "render_judge.hpp"

#include <fmt/format.h>

namespace grader {

// A render test: the student's image against the reference, under the rubric's image
// tolerance (images/compare_images.hpp), with the metrics written out.
Verdict judge_render_image(const std::string& description, const JudgeInput& input)
{
    auto const student = input.student.find(0), reference = input.reference.find(0);
    if (reference == input.reference.end())
        return {false, "the reference image is missing: run `grader references`"};
    if (student == input.student.end())
        return {false, "no image was observed"};
    if (student->second.is_object() && student->second.contains("unrenderable") && student->second["unrenderable"].is_string())
        return {false, description + "\n" + student->second["unrenderable"].get<std::string>() + "\n"};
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

    std::string output = description + "\n";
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

}  // namespace grader
