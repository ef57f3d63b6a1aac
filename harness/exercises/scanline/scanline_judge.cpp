#include "judge/verdict.hpp"

#include "cases/find_test.hpp"
#include "exercises/scanline/scanline_cases.hpp"
#include "judge/raster_picture.hpp"
#include "judge/show.hpp"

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

}  // namespace

Verdict judge_scanline(const JudgeInput& input)
{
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
