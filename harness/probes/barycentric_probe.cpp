#include "probe.hpp"

#include "barycentric.hpp"
#include "cases/barycentric_cases.hpp"
#include "cases/find_test.hpp"

namespace grader::probe {

using namespace cases::barycentric;

void run_test(const std::string& name, ObservationWriter& out)
{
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
