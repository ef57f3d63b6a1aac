#include "probe.hpp"

#include "cases/find_test.hpp"
#include "cases/matrices_cases.hpp"
#include "matrices.hpp"

#include <cmath>

namespace grader::probe {

using namespace cases::matrices;

namespace {

json call(Function function, Case const& c)
{
    switch (function) {
    case Function::translation: return encode(ex::translation(c.t));
    case Function::scaling: return encode(ex::scaling(c.s));
    case Function::rotation: return encode(ex::rotation(c.axis, c.angle));
    case Function::model_matrix: return encode(ex::model_matrix(c.t, c.R, c.s));
    case Function::perspective: return encode(ex::perspective(c.fov, c.aspect, c.z_near, c.z_far));
    case Function::camera_matrix: return encode(ex::camera_matrix(c.eye, c.target, c.up));
    case Function::view_matrix: return encode(ex::view_matrix(c.m));
    case Function::normal_matrix: return encode(ex::normal_matrix(c.m));
    case Function::to_ndc: return encode(ex::to_ndc(c.m, c.p));
    }
    return nullptr;
}

}  // namespace

// For `grader chart`: the student's projection for z_near from 1e-5 to 10 (z_far 1000).
void measure_depth(ObservationWriter& out)
{
    int k = 0;
    for (double z_near = 1e-5; z_near <= 10.001; z_near *= std::sqrt(10.0))
        out.value(k++, {{"z_near", z_near}, {"matrix", encode(ex::perspective(1.0472f, 1.0f, float(z_near), 1000.0f))}});
}

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "measure_depth")
        return measure_depth(out);
    Test const& test = cases::find_test(tests(), name);
    for (int k = 0; k < int(test.cases.size()); ++k)
        out.value(k, call(test.function, test.cases[k]));
}

std::vector<std::string> all_tests() { return cases::test_names(tests()); }

}  // namespace grader::probe
