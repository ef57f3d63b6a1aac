#include "probes/probe.hpp"
#include "observation/timing.hpp"

#include "bresenham.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include "exercises/bresenham/bresenham_cases.hpp"
#include "cases/find_test.hpp"

namespace grader::probe {

using namespace cases::bresenham;

namespace {

// The notes' loop with its float error term, in every octant: the other method the charts compare.
std::vector<glm::ivec2> float_bresenham(glm::ivec2 p0, glm::ivec2 p1)
{
    glm::ivec2 const d = p1 - p0;
    bool const steep = std::abs(d.y) > std::abs(d.x);
    int const major = steep ? std::abs(d.y) : std::abs(d.x);
    float const a = major == 0 ? 0.0f : float(steep ? d.x : d.y) / float(major);
    std::vector<glm::ivec2> pixels;
    float error = 0;
    int minor = 0;
    int const step = (steep ? d.y : d.x) >= 0 ? 1 : -1, minor_step = a >= 0 ? 1 : -1;
    for (int k = 0; k <= major; ++k) {
        pixels.push_back(steep ? glm::ivec2(p0.x + minor, p0.y + step * k) : glm::ivec2(p0.x + step * k, p0.y + minor));
        error += std::abs(a);
        if (error >= 0.5f) {
            minor += minor_step;
            error -= 1.0f;
        }
    }
    return pixels;
}

// The largest distance from the pixels to the ideal line, along the minor axis.
double largest_distance(glm::ivec2 p0, glm::ivec2 p1, const std::vector<glm::ivec2>& pixels)
{
    glm::dvec2 const d(p1 - p0);
    bool const steep = std::abs(d.y) > std::abs(d.x);
    double largest = 0;
    for (glm::ivec2 p : pixels) {
        double const t = steep ? (p.y - p0.y) / d.y : (p.x - p0.x) / d.x;
        largest = std::max(largest, std::abs(steep ? p.x - (p0.x + t * d.x) : p.y - (p0.y + t * d.y)));
    }
    return largest;
}

// For `grader chart`: the student's lines against the float loop, interleaved: time per line and
// largest distance to the ideal line, for lengths up to 10^6 pixels.
void measure_lines(ObservationWriter& out)
{
    int k = 0;
    for (int length : {10, 100, 1000, 10000, 100000, 1000000}) {
        glm::ivec2 const p0(-7, 3), p1 = p0 + glm::ivec2(length, int(0.37 * length) + 1);
        int const repeat = std::max(1, 100000 / length);
        std::map<std::string, std::vector<double>> times;
        std::map<std::string, double> distance;
        for (int round = 0; round < 5; ++round)
            for (bool integer : {true, false}) {
                std::vector<glm::ivec2> pixels;
                auto const start = std::chrono::steady_clock::now();
                for (int r = 0; r < repeat; ++r)
                    pixels = integer ? ex::bresenham(p0, p1) : float_bresenham(p0, p1);
                char const* method = integer ? "yours" : "float";
                times[method].push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() / repeat);
                distance[method] = pixels.empty() ? -1 : largest_distance(p0, p1, pixels);
            }
        json value = {{"length", length}};
        for (auto& [method, t] : times)
            value[method] = {{"us", timing_json(t)}, {"distance", distance[method]}};
        out.value(k++, value);
    }
}

}  // namespace

// The speed test: each block's lines, drawn, and sent whole (the grader checks a sample of them).
void serve_timed(const std::string& test, timed::Server& server)
{
    if (test != "speed")
        throw std::runtime_error("bresenham has no timed test " + test);
    timed::Command command;
    while (server.next(command)) {
        for (Line const& line : speed_block(command.seed, command.count))
            timed::add_record(server.answer(), ex::bresenham(line.p0, line.p1));
        server.send();
    }
}

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "measure_lines")
        return measure_lines(out);
    Test const& test = cases::find_test(tests(), name);
    for (int k = 0; k < int(test.lines.size()); ++k)
        out.value(k, encode(ex::bresenham(test.lines[k].p0, test.lines[k].p1)));
}

std::vector<std::string> all_tests() { return cases::test_names(tests()); }

}  // namespace grader::probe
