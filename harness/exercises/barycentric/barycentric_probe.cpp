#include "probes/probe.hpp"

#include "barycentric.hpp"

#include <cmath>
#include "exercises/barycentric/barycentric_cases.hpp"
#include "cases/find_test.hpp"

namespace grader::probe {

using namespace cases::barycentric;

// For `grader chart`: barycentric coordinates of the centroid of slivers of height h (base 1,
// far from the origin), h from 1 down to 1e-8.
void measure_slivers(ObservationWriter& out)
{
    int k = 0;
    for (double h = 1; h >= 1e-8; h /= std::sqrt(10.0)) {
        glm::vec3 const a(100, 200, 300), b = a + glm::vec3(1, 0, 0), c = a + glm::vec3(0.37f, float(h), 0);
        glm::vec3 const p = (a + b + c) / 3.0f;
        out.value(k++, {{"height", h}, {"a", encode(a)}, {"b", encode(b)}, {"c", encode(c)}, {"p", encode(p)},
                        {"bary", encode(ex::barycentric(p, a, b, c))}});
    }
}

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "measure_slivers")
        return measure_slivers(out);
    Test const& test = cases::find_test(tests(), name);
    for (int k = 0; k < int(test.cases.size()); ++k) {
        Case const& c = test.cases[k];
        switch (test.function) {
        case Function::barycentric: out.value(k, encode(ex::barycentric(c.p, c.a, c.b, c.c))); break;
        case Function::inside_triangle: out.value(k, encode(ex::inside_triangle(c.p, c.a, c.b, c.c))); break;
        case Function::interpolate: out.value(k, encode(ex::interpolate(c.p, c.a, c.b, c.c))); break;
        case Function::ray_triangle: out.value(k, encode(ex::ray_triangle(c.p, c.dir, c.a, c.b, c.c))); break;
        }
    }
}

std::vector<std::string> all_tests() { return cases::test_names(tests()); }

}  // namespace grader::probe
