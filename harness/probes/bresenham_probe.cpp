#include "probe.hpp"

#include "bresenham.hpp"
#include "cases/bresenham_cases.hpp"
#include "cases/find_test.hpp"

namespace grader::probe {

using namespace cases::bresenham;

void run_test(const std::string& name, ObservationWriter& out)
{
    Test const& test = cases::find_test(tests(), name);
    for (int k = 0; k < int(test.lines.size()); ++k)
        out.value(k, encode(ex::bresenham(test.lines[k].p0, test.lines[k].p1)));
}

std::vector<std::string> all_tests() { return cases::test_names(tests()); }

}  // namespace grader::probe
