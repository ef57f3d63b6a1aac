#include "probes/probe.hpp"
#include "observation/timing.hpp"
#include "observation/timed_protocol.hpp"

#include "cases/find_test.hpp"
#include "exercises/normals/normals_cases.hpp"
#include "gl/mesh_renderer.hpp"
#include "probes/gpu_programs.hpp"
#include "normals.hpp"

#include <algorithm>
#include <cstring>
#include <chrono>
#include <cstdint>
#include <stdexcept>

namespace grader::probe {

using namespace cases::normals;

namespace {

GpuPrograms& gpu() { return gpu_programs({{"mesh", "mesh.vert", "mesh.frag"}}, {}); }

json render(const RenderTest& test)
{
    GpuPrograms& gpu = probe::gpu();
    RenderMesh const mesh{test.mesh.position, ex::vertex_normals(test.mesh.position, test.mesh.connectivity), {}, {},
                          test.mesh.connectivity};
    return rendered([&] { return render_mesh(gpu.gl(), gpu.program("mesh"), mesh, sized(test.view), 0, 0); });
}

// For `grader chart`: the student's normals of the irregular spheres, and the median time of a call.
void measure_normals(ObservationWriter& out)
{
    int k = 0;
    for (TestMesh const& mesh : irregular_spheres()) {
        std::vector<double> times;
        std::vector<glm::vec3> normals;
        for (int round = 0; round < 9; ++round) {
            auto const start = std::chrono::steady_clock::now();
            normals = ex::vertex_normals(mesh.position, mesh.connectivity);
            times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        out.value(k++, {{"normals", encode(normals)}, {"ms", timing_json(times)}});
    }
}

}  // namespace

// The speed test: each block's mesh, drawn; the function its seed names, called once; every row's
// values sent (the grader checks a sample of them against the reference's).
void serve_timed(const std::string& test, timed::Server& server)
{
    if (test != "speed")
        throw std::runtime_error("normals has no timed test " + test);
    timed::Command command;
    std::vector<std::uint32_t> words;
    while (server.next(command)) {
        TestMesh const mesh = speed_mesh(command.seed, command.count);
        std::size_t const columns = speed_columns;
        if (speed_function(command.seed) == Function::vertex_normals) {
            std::vector<glm::vec3> const normals = ex::vertex_normals(mesh.position, mesh.connectivity);
            for (std::size_t row = 0; row < command.count; ++row) {
                words.assign(1, std::uint32_t(normals.size()));
                for (std::size_t v = row * columns; v < (row + 1) * columns && v < normals.size(); ++v)
                    for (int axis = 0; axis < 3; ++axis) {
                        std::uint32_t word = 0;
                        std::memcpy(&word, &normals[v][axis], sizeof word);
                        words.push_back(word);
                    }
                timed::add_record(server.answer(), words);
            }
        } else {
            std::vector<std::vector<int>> const rings = ex::one_ring(int(mesh.position.size()), mesh.connectivity);
            for (std::size_t row = 0; row < command.count; ++row) {
                words.assign(1, std::uint32_t(rings.size()));
                for (std::size_t v = row * columns; v < (row + 1) * columns && v < rings.size(); ++v) {
                    words.push_back(std::uint32_t(rings[v].size()));
                    for (int triangle : rings[v])
                        words.push_back(std::uint32_t(triangle));
                }
                timed::add_record(server.answer(), words);
            }
        }
        server.send();
    }
}

void run_test(const std::string& name, ObservationWriter& out)
{
    if (name == "measure_normals")
        return measure_normals(out);
    if (run_gpu_test(name, out, gpu, render_tests(), render))
        return;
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

std::vector<std::string> all_tests() { return test_names(); }

}  // namespace grader::probe
