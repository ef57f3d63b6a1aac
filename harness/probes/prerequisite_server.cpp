// The prerequisite server (prerequisite_wire.hpp): the reference functions that dependent
// exercises call, linked with the references and run by the grader beside the student's test
// program; it reads calls on file descriptor 3 and answers on 4 until the calls end. The calls
// are the student's: what the references do not check (an index out of range, a line too long
// to hold) is refused here.
#include "prerequisite_wire.hpp"

#include "barycentric.hpp"
#include "bresenham.hpp"
#include "normals.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace {

using namespace grader::prerequisites;

constexpr std::uint8_t ok = 0;

void answer_one(Reader& in, Writer& out)
{
    auto const function = Function(in.value<std::uint8_t>());
    auto const vec3 = [&] { return in.value<glm::vec3>(); };
    switch (function) {
    case Function::bresenham: {
        auto const p0 = in.value<glm::ivec2>(), p1 = in.value<glm::ivec2>();
        glm::i64vec2 const d = glm::i64vec2(p1) - glm::i64vec2(p0);
        if (std::max(std::abs(d.x), std::abs(d.y)) >= std::int64_t(most_elements))
            throw std::runtime_error("a line of more than 2^24 pixels");
        out.value(ok);
        out.array(ex::bresenham(p0, p1));
        return;
    }
    case Function::barycentric: {
        glm::vec3 const p = vec3(), a = vec3(), b = vec3(), c = vec3();
        std::optional<glm::vec3> const bary = ex::barycentric(p, a, b, c);
        out.value(std::uint8_t(bary.has_value()));
        out.value(bary.value_or(glm::vec3(0)));
        return;
    }
    case Function::inside_triangle: {
        glm::vec3 const p = vec3(), a = vec3(), b = vec3(), c = vec3();
        out.value(std::uint8_t(ex::inside_triangle(p, a, b, c)));
        return;
    }
    case Function::interpolate: {
        glm::vec3 const bary = vec3(), v0 = vec3(), v1 = vec3(), v2 = vec3();
        out.value(ok);
        out.value(ex::interpolate(bary, v0, v1, v2));
        return;
    }
    case Function::ray_triangle: {
        glm::vec3 const origin = vec3(), dir = vec3(), a = vec3(), b = vec3(), c = vec3();
        std::optional<float> const t = ex::ray_triangle(origin, dir, a, b, c);
        out.value(std::uint8_t(t.has_value()));
        out.value(t.value_or(0.0f));
        return;
    }
    case Function::vertex_normals: {
        auto const position = in.array<glm::vec3>();
        auto const connectivity = in.array<glm::uvec3>();
        for (glm::uvec3 const& t : connectivity)
            if (std::max({t.x, t.y, t.z}) >= position.size())
                throw std::runtime_error("a triangle's index is out of range");
        out.value(ok);
        out.array(ex::vertex_normals(position, connectivity));
        return;
    }
    case Function::one_ring: {
        auto const count = in.value<int>();
        auto const connectivity = in.array<glm::uvec3>();
        if (count < 0 || std::uint32_t(count) > most_elements)
            throw std::runtime_error("one_ring of " + std::to_string(count) + " vertices");
        for (glm::uvec3 const& t : connectivity)
            if (std::max({t.x, t.y, t.z}) >= std::uint32_t(count))
                throw std::runtime_error("a triangle's index is out of range");
        auto const rings = ex::one_ring(count, connectivity);
        out.value(ok);
        out.value(std::uint32_t(rings.size()));
        for (auto const& ring : rings)
            out.array(ring);
        return;
    }
    }
    throw std::runtime_error("no such function: " + std::to_string(int(function)));
}

}  // namespace

int main()
{
    Reader in(3);
    while (true) {
        Writer out;
        try {
            answer_one(in, out);
        } catch (Ended const&) {
            return 0;  // the calls ended: the test program has
        } catch (std::exception const& refusal) {  // bad_alloc too
            out.bytes.clear();
            out.value(refused);
            std::string const message = refusal.what();
            out.array(std::vector<char>(message.begin(), message.end()));
            try {
                write_all(4, out.bytes);
            } catch (std::exception const&) {
                return 0;
            }
            return 1;  // what follows the refused call cannot be read
        }
        try {
            write_all(4, out.bytes);
        } catch (std::exception const&) {
            return 0;
        }
    }
}
