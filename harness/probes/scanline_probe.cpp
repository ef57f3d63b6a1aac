#include "probe.hpp"

#include "cases/find_test.hpp"
#include "cases/scanline_cases.hpp"
#include "scanline.hpp"

namespace grader::probe {

using namespace cases::scanline;

namespace {

ex::ScreenVertex screen_vertex(Vertex const& v) { return {v.pixel, v.depth, v.color}; }

// a table as [[y, x_min, x_max], ...]
json encode_table(const std::vector<ex::Span>& table)
{
    json rows = json::array();
    for (ex::Span const& span : table)
        rows.push_back({span.y, span.x_min, span.x_max});
    return rows;
}

// a canvas as {"color": [[r,g,b], ...], "depth": [...]}, pixel (x, y) at y * width + x
json encode_canvas(const ex::Canvas& canvas)
{
    return {{"color", encode(canvas.color)}, {"depth", encode(canvas.depth)}};
}

}  // namespace

void run_test(const std::string& name, ObservationWriter& out)
{
    Test const& test = cases::find_test(tests(), name);
    for (int k = 0; k < int(test.cases.size()); ++k) {
        Case const& c = test.cases[k];
        if (test.function == Function::scanline_table) {
            Triangle const& t = c.triangles.front();
            out.value(k, encode_table(ex::scanline_table(t.v0.pixel, t.v1.pixel, t.v2.pixel)));
        } else {
            ex::Canvas canvas(canvas_width, canvas_height);
            for (Triangle const& t : c.triangles)
                ex::rasterize(canvas, screen_vertex(t.v0), screen_vertex(t.v1), screen_vertex(t.v2));
            out.value(k, encode_canvas(canvas));
        }
    }
}

std::vector<std::string> all_tests() { return cases::test_names(tests()); }

}  // namespace grader::probe
