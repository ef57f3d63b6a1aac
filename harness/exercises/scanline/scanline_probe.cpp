#include "probes/probe.hpp"
#include "observation/timing.hpp"
#include "observation/timed_protocol.hpp"

#include "cases/find_test.hpp"
#include "exercises/scanline/scanline_cases.hpp"
#include "scanline.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <stdexcept>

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

// The other textbook rasterizer, for comparison: every pixel of the bounding box, kept when its
// barycentric coordinates (edge functions) are all >= 0.
void bounding_box_rasterize(ex::Canvas& canvas, const ex::ScreenVertex& v0, const ex::ScreenVertex& v1, const ex::ScreenVertex& v2)
{
    glm::vec2 const a(v0.pixel), b(v1.pixel), c(v2.pixel);
    auto const edge = [](glm::vec2 p, glm::vec2 q, glm::vec2 r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
    float const area = edge(a, b, c);
    if (area == 0)
        return;
    glm::ivec2 const low = glm::max(glm::min(glm::min(v0.pixel, v1.pixel), v2.pixel), glm::ivec2(0));
    glm::ivec2 const high = glm::min(glm::max(glm::max(v0.pixel, v1.pixel), v2.pixel), glm::ivec2(canvas.width - 1, canvas.height - 1));
    for (int y = low.y; y <= high.y; ++y)
        for (int x = low.x; x <= high.x; ++x) {
            glm::vec2 const p(x, y);
            glm::vec3 const bary = glm::vec3(edge(b, c, p), edge(c, a, p), edge(a, b, p)) / area;
            if (bary.x < 0 || bary.y < 0 || bary.z < 0)
                continue;
            float const depth = bary.x * v0.depth + bary.y * v1.depth + bary.z * v2.depth;
            std::size_t const k = std::size_t(y) * canvas.width + x;
            if (depth < canvas.depth[k]) {
                canvas.depth[k] = depth;
                canvas.color[k] = bary.x * v0.color + bary.y * v1.color + bary.z * v2.color;
            }
        }
}

// For `grader chart`: the time per triangle of the student's rasterize() and of the bounding box,
// interleaved, for triangles of growing size on a 512x512 canvas.
void measure_raster(ObservationWriter& out)
{
    ex::Canvas canvas(512, 512);
    int k = 0;
    for (int size : {4, 8, 16, 32, 64, 128, 256, 448}) {
        ex::ScreenVertex const v0{{20, 20}, 0.5f, {1, 0, 0}}, v1{{20 + size, 20 + size / 3}, 0.5f, {0, 1, 0}},
            v2{{20 + size / 4, 20 + size}, 0.5f, {0, 0, 1}};
        int const repeat = std::max(1, 200000 / (size * size));
        std::map<std::string, std::vector<double>> times;
        for (int round = 0; round < 7; ++round)
            for (bool scanline : {true, false}) {
                auto const start = std::chrono::steady_clock::now();
                for (int r = 0; r < repeat; ++r) {
                    std::fill(canvas.depth.begin(), canvas.depth.begin() + 512 * (size + 30), 1.0f);
                    (scanline ? ex::rasterize : bounding_box_rasterize)(canvas, v0, v1, v2);
                }
                times[scanline ? "scanline" : "bounding_box"].push_back(
                    std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / repeat);
            }
        json value = {{"size", size}};
        for (auto& [method, t] : times)
            value[method] = timing_json(t);
        out.value(k++, value);
    }
}

}  // namespace

// The speed test: each block's triangles, drawn, rasterized into a fresh canvas (rasterize(), and
// through it scanline_table() and the bresenham() and barycentric() it is linked with: the
// student's own in the student's program); every pair of rows sent (the grader checks a sample of
// them against the reference's).
void serve_timed(const std::string& test, timed::Server& server)
{
    if (test != "speed")
        throw std::runtime_error("scanline has no timed test " + test);
    timed::Command command;
    std::vector<float> values;
    while (server.next(command)) {
        std::vector<Triangle> const triangles = speed_triangles(command.seed, command.count);
        ex::Canvas canvas(speed_width, speed_rows_per_record * int(command.count));
        for (Triangle const& t : triangles)
            ex::rasterize(canvas, screen_vertex(t.v0), screen_vertex(t.v1), screen_vertex(t.v2));
        std::size_t const per_record = std::size_t(speed_rows_per_record) * speed_width;
        for (std::size_t record = 0; record < command.count; ++record) {
            values.clear();
            for (std::size_t k = record * per_record; k < (record + 1) * per_record && k < canvas.depth.size(); ++k)
                values.insert(values.end(), {canvas.color[k].r, canvas.color[k].g, canvas.color[k].b, canvas.depth[k]});
            timed::add_record(server.answer(), values);
        }
        server.send();
    }
}

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "measure_raster")
        return measure_raster(out);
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
