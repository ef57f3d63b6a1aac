#include "judge/verdict.hpp"

#include "cases/find_test.hpp"
#include "exercises/scanline/scanline_cases.hpp"
#include "judge/raster_picture.hpp"
#include "judge/show.hpp"
#include "judge/speed_score.hpp"
#include "observation/timed_protocol.hpp"

#include <fmt/format.h>

#include <cstdint>

#include <cmath>

namespace grader {

namespace {

using namespace cases::scanline;
using glm::ivec2;
using glm::ivec3;

std::string show_triangle(Triangle const& t)
{
    return fmt::format("{}, {}, {}", show(t.v0.pixel), show(t.v1.pixel), show(t.v2.pixel));
}

std::vector<ivec3> table_of(const json& j)
{
    return decode_vector(j, [](const json& row) { return decode_vec<3, int>(row); });
}

PixelSet covered_by(const std::vector<ivec3>& table)
{
    PixelSet pixels;
    for (ivec3 const& span : table)
        for (std::int64_t x = span.y; x <= span.z && x - span.y < 256; ++x)  // 64 bits: a span may end at INT_MAX
            pixels.insert({int(x), span.x});
    return pixels;
}

constexpr std::size_t rows_shown = 40;

// The two tables row by row, the rows that differ marked (the first rows_shown).
std::string table_diff(const std::vector<ivec3>& expected, const std::vector<ivec3>& got)
{
    auto const row = [](const std::vector<ivec3>& table, std::size_t k) {
        return k < table.size() ? fmt::format("y={:<3} {:>3} .. {:<3}", table[k].x, table[k].y, table[k].z)
                                : std::string("(no row)");
    };
    std::string text = fmt::format("    {:<22} {:<22}\n", "expected", "got");
    std::size_t const rows = std::max(expected.size(), got.size()), shown = std::min<std::size_t>(rows, rows_shown);
    for (std::size_t k = 0; k < shown; ++k) {
        bool const same = k < expected.size() && k < got.size() && expected[k] == got[k];
        text += fmt::format("    {:<22} {:<22}{}\n", row(expected, k), row(got, k), same ? "" : " <--");
    }
    if (shown < rows)
        text += fmt::format("    ... and {} rows more\n", rows - shown);
    return text;
}

std::optional<std::string> check_table(int k, Case const& c, const json& s, const json& r)
{
    std::vector<ivec3> const got = table_of(s), expected = table_of(r);
    if (got == expected)
        return std::nullopt;
    std::string message = fmt::format("case {} ({}): scanline_table({})\n", k, c.label, show_triangle(c.triangles.front()));
    if (got.size() > expected.size() + rows_shown)  // red team 11: 68000 rows cost the grader 1 GB to picture
        return message + fmt::format("    {} rows, expected {}: one row per line of pixels the triangle covers\n",
                                     got.size(), expected.size());
    message += table_diff(expected, got);
    std::string const picture = raster_picture(covered_by(expected), covered_by(got));
    return picture.empty() ? message : message + "  the spans, expected against yours:\n" + picture;
}

struct Image {
    std::vector<glm::vec3> color;
    std::vector<float> depth;
};

Image image_of(const json& j)
{
    if (!j.is_object() || !j.contains("color") || !j.contains("depth"))
        throw DecodeError("expected a canvas");
    Image image{decode_vector(j["color"], [](const json& c) { return decode_vec<3, float>(c); }),
                decode_vector(j["depth"], [](const json& d) { return decode_float(d); })};
    std::size_t const size = std::size_t(canvas_width) * canvas_height;
    if (image.color.size() != size || image.depth.size() != size)
        throw DecodeError("the canvas has the wrong size");
    return image;
}

// A drawn pixel is one whose depth left the cleared value 1.0.
std::optional<std::string> compare_images(const Image& got, const Image& expected, double tolerance)
{
    PixelSet drawn_expected, drawn_got, wrong;
    std::string examples;
    int wrong_count = 0;
    for (int y = 0; y < canvas_height; ++y)
        for (int x = 0; x < canvas_width; ++x) {
            std::size_t const i = std::size_t(y) * canvas_width + x;
            bool const e = expected.depth[i] < 1.0f, g = !(got.depth[i] >= 1.0f);  // NaN counts as drawn
            if (e)
                drawn_expected.insert({x, y});
            if (g)
                drawn_got.insert({x, y});
            bool const same = close(got.color[i], expected.color[i], tolerance) && close(got.depth[i], expected.depth[i], tolerance);
            if (e && g && !same) {
                wrong.insert({x, y});
                if (++wrong_count <= 3)
                    examples += fmt::format("    pixel ({}, {}): expected colour {} depth {}, got colour {} depth {}\n", x,
                                            y, show(expected.color[i]), show(expected.depth[i]), show(got.color[i]),
                                            show(got.depth[i]));
            } else if (!e && !g && !same) {
                wrong_count++;  // an undrawn pixel whose colour changed
            }
        }
    if (drawn_expected == drawn_got && wrong_count == 0)
        return std::nullopt;

    int missing = 0, extra = 0;
    for (ivec2 p : drawn_expected)
        missing += drawn_got.count(p) == 0;
    for (ivec2 p : drawn_got)
        extra += drawn_expected.count(p) == 0;
    std::string message = fmt::format("    {} pixels MISSING, {} EXTRA, {} with WRONG DATA (colour or depth off by more than {})\n",
                                      missing, extra, wrong_count, tolerance);
    message += examples;
    return message + raster_picture(drawn_expected, drawn_got, wrong);
}

std::string describe_drawing(Case const& c)
{
    std::string text;
    for (Triangle const& t : c.triangles)
        text += fmt::format("    triangle {} depth {} {} {}\n", show_triangle(t), show(t.v0.depth), show(t.v1.depth),
                            show(t.v2.depth));
    return text;
}

// What the speed test's time is made of, for its messages.
constexpr char const* speed_includes =
    "The time is that of your rasterize() and scanline_table() with your own bresenham() and barycentric() (your "
    "scanline.cpp, bresenham.cpp and barycentric.cpp compiled together, as a student's kit builds them), against the "
    "reference's three files.";

std::string speed_scene(std::uint32_t count)
{
    return fmt::format("{} triangles drawn as the test ran (small, large, slivers, degenerate, some off the canvas) on a "
                       "{}x{} canvas", count, speed_width, speed_rows_per_record * count);
}

// The triangles of `triangles` whose bounding box holds the pixel (for the speed test's message).
std::string covering(const std::vector<Triangle>& triangles, ivec2 pixel)
{
    std::string text;
    int shown = 0, found = 0;
    for (std::size_t k = 0; k < triangles.size(); ++k) {
        Triangle const& t = triangles[k];
        ivec2 const low = glm::min(glm::min(t.v0.pixel, t.v1.pixel), t.v2.pixel);
        ivec2 const high = glm::max(glm::max(t.v0.pixel, t.v1.pixel), t.v2.pixel);
        if (pixel.x < low.x || pixel.y < low.y || pixel.x > high.x || pixel.y > high.y)
            continue;
        ++found;
        if (shown++ < 4)
            text += fmt::format("    triangle {}: {} depth {} {} {}\n", k, show_triangle(t),
                                show(t.v0.depth), show(t.v1.depth), show(t.v2.depth));
    }
    if (found > shown)
        text += fmt::format("    ... and {} triangles more\n", found - shown);
    return found ? "  the triangles whose bounding box holds it, in the order drawn (triangle 0 first):\n" + text
                 : "  no triangle's bounding box holds it\n";
}

// One sampled record (two rows of the canvas) of the student's against the reference's on the
// same triangles: the same pixels drawn (depth below 1), colour and depth within the tolerance.
std::optional<std::string> check_speed_rows(const TimedBlock& block, std::uint32_t index, std::string_view yours,
                                            double tolerance)
{
    auto const reference_record = block.reference_sample.find(index);
    if (reference_record == block.reference_sample.end())
        throw std::logic_error("the reference's output for these rows was not kept");
    std::vector<float> const expected = timed::elements_of<float>(reference_record->second);
    std::vector<float> const got = timed::elements_of<float>(yours);
    int const first_row = speed_rows_per_record * int(index);
    std::string const head = fmt::format("rasterize() of {}, rows {} and {}: ", speed_scene(block.count), first_row,
                                         first_row + 1);
    if (yours.size() % sizeof(float) != 0 || got.size() != expected.size())
        return head + "the test program's record of the rows is not one (was the program's memory overwritten?)";
    int missing = 0, extra = 0, wrong = 0;
    std::optional<std::size_t> example;
    for (std::size_t pixel = 0; 4 * pixel + 3 < expected.size(); ++pixel) {
        float const* e = &expected[4 * pixel];
        float const* g = &got[4 * pixel];
        bool const drawn_expected = e[3] < 1.0f, drawn_got = !(g[3] >= 1.0f);  // NaN counts as drawn
        bool const same = close(glm::vec3(g[0], g[1], g[2]), glm::vec3(e[0], e[1], e[2]), tolerance) &&
                          close(g[3], e[3], tolerance);
        if (drawn_expected && !drawn_got)
            ++missing;
        else if (!drawn_expected && drawn_got)
            ++extra;
        else if (!same)
            ++wrong;
        else
            continue;
        if (!example)
            example = pixel;
    }
    if (!example)
        return std::nullopt;
    ivec2 const at(int(*example % speed_width), first_row + int(*example / speed_width));
    float const* e = &expected[4 * *example];
    float const* g = &got[4 * *example];
    auto const pixel_text = [](const float* p) {
        return p[3] >= 1.0f ? std::string("not drawn")
                            : fmt::format("colour {} depth {}", show(glm::vec3(p[0], p[1], p[2])), show(p[3]));
    };
    return head + fmt::format("{} pixels MISSING, {} EXTRA, {} with WRONG DATA (colour or depth off by more than {}); "
                              "pixel ({}, {}): expected {}, got {}\n{}",
                              missing, extra, wrong, tolerance, at.x, at.y, pixel_text(e), pixel_text(g),
                              covering(speed_triangles(block.seed, block.count), at));
}

// Speed counts only for right images: every sampled pair of rows must be the reference's.
Verdict judge_speed(const JudgeInput& input)
{
    if (!input.blocks)
        return {false, "the speed test was not timed"};
    double const tolerance = input.tolerance_or(1e-3);  // the fill tests'
    std::optional<std::string> const wrong =
        first_wrong_output(*input.blocks, [&](const TimedBlock& block, std::uint32_t index, std::string_view output) {
            return check_speed_rows(block, index, output, tolerance);
        });
    if (wrong)
        return {false, "speed counts only for right images: " + *wrong + speed_includes +
                           " A bug in your bresenham() or barycentric() shows here, and only here: the other tests call "
                           "the reference's.\n"};
    Verdict verdict = score_speed(
        *input.blocks, input.speed,
        fmt::format("triangles (small, large, slivers, degenerate, some off the canvas; rasterized on a {}x{} canvas)",
                    speed_width, speed_rows_per_record * (input.blocks->empty() ? 0 : input.blocks->front().count)));
    verdict.output += std::string(speed_includes) + "\n";
    if (!verdict.passed && verdict.speed_ratio && *verdict.speed_ratio > input.speed.full_marks_at)
        verdict.output += "The reference walks each span of the table once, from x_min to x_max, calling barycentric() "
                          "for the pixels on the canvas; what costs more: pixels visited outside the spans (a bounding "
                          "box, the whole canvas), the table or a triangle computed again, a slow bresenham() or "
                          "barycentric() (yours are timed too), a copy of the canvas\n";
    return verdict;
}

}  // namespace

// A block of the speed test that the student's program did not finish: what it drew, what the
// time includes, and what makes code that slow.
std::string scanline_unfinished_block(const std::string& test, const TimedBlock& block)
{
    if (test != "speed")
        return "";
    std::string const reference =
        block.reference_seconds > 0
            ? fmt::format(", where the reference's takes {:.1f} ms (its fastest block here): yours took over {:.0f}x its "
                          "time", 1000 * block.reference_seconds, block.student_seconds / block.reference_seconds)
            : "";
    double const canvas = double(speed_width) * speed_rows_per_record * block.count;
    return fmt::format("The block was rasterize() of {}: yours used more than {:g} s of CPU time{}. {} Visiting every "
                       "pixel of the canvas for every triangle is {} x {:g} = {:.1e} pixels here, where the triangles' "
                       "spans hold under a million: fill only each span of the scanline table, from x_min to x_max.",
                       speed_scene(block.count), block.student_seconds, reference, speed_includes, block.count, canvas,
                       canvas * block.count);
}

Verdict judge_scanline(const JudgeInput& input)
{
    if (input.test == "speed")
        return judge_speed(input);
    Test const& test = cases::find_test(tests(), input.test);
    double const tolerance = input.tolerance_or(1e-3);

    Verdict verdict = judge_each_case(input, int(test.cases.size()), [&](int k, const json& s, const json& r) -> std::optional<std::string> {
        Case const& c = test.cases[k];
        if (test.function == Function::scanline_table)
            return check_table(k, c, s, r);
        std::optional<std::string> const problem = compare_images(image_of(s), image_of(r), tolerance);
        if (!problem)
            return std::nullopt;
        return fmt::format("case {} ({}): rasterize() on a {}x{} canvas of\n{}{}", k, c.label, canvas_width,
                           canvas_height, describe_drawing(c), *problem);
    });

    // the contract: the image does not depend on the order the triangles are drawn in
    if (verdict.passed && input.test == "draw_order") {
        for (int k = 0; k + 1 < int(test.cases.size()); k += 2) {
            if (compare_images(image_of(input.student.at(k)), image_of(input.student.at(k + 1)), tolerance))
                return {false, fmt::format("the image changes with the draw order: case {} ({}) differs from case {} ({})",
                                           k, test.cases[k].label, k + 1, test.cases[k + 1].label)};
        }
    }
    return verdict;
}

}  // namespace grader
