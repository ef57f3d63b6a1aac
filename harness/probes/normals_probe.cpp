#include "probe.hpp"

#include "cases/find_test.hpp"
#include "cases/normals_cases.hpp"
#include "normals.hpp"

namespace grader::probe {

using namespace cases::normals;

void run_test(const std::string& name, ObservationWriter& out)
{
    Test const& test = cases::find_test(tests(), name);
    for (int k = 0; k < int(test.meshes.size()); ++k) {
        TestMesh const& mesh = test.meshes[k];
        if (test.function == Function::vertex_normals) {
            out.value(k, encode(ex::vertex_normals(mesh.position, mesh.connectivity)));
        } else {
            json rings = json::array();
            for (std::vector<int> const& ring : ex::one_ring(int(mesh.position.size()), mesh.connectivity))
                rings.push_back(ring);
            out.value(k, rings);
        }
    }
}

std::vector<std::string> all_tests() { return cases::test_names(tests()); }

}  // namespace grader::probe
