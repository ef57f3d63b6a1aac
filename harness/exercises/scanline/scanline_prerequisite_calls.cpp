// What scanline's code may ask the prerequisite server (probes/prerequisite_server.hpp): the
// reference bresenham between two vertices of a triangle of the tests being run, the reference
// barycentric in one of those triangles (the contract's (x, y, 0)), and interpolate. Nothing of
// the bresenham or barycentric tests: their lines and triangles are not scanline's.
#include "scanline_cases.hpp"

#include "probes/prerequisite_server.hpp"

#include <algorithm>

namespace grader::prerequisites {

CallerCases scanline_caller_cases(const std::vector<std::string>& tests)
{
    CallerCases caller;
    caller.functions = {"bresenham", "barycentric", "interpolate"};
    for (cases::scanline::Test const& test : cases::scanline::tests()) {
        if (std::find(tests.begin(), tests.end(), test.name) == tests.end())
            continue;
        for (cases::scanline::Case const& c : test.cases)
            for (cases::scanline::Triangle const& t : c.triangles) {
                for (glm::ivec2 pixel : {t.v0.pixel, t.v1.pixel, t.v2.pixel})
                    caller.pixels.push_back(pixel);
                caller.triangles.push_back({glm::vec2(t.v0.pixel), glm::vec2(t.v1.pixel), glm::vec2(t.v2.pixel)});
            }
    }
    return caller;
}

}  // namespace grader::prerequisites
