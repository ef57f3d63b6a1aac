// The prerequisite server (prerequisite_wire.hpp): the reference functions that dependent
// exercises call (each exercise's NAME_prerequisite_server.cpp), linked with the references and
// run by the grader beside the student's test program; it reads calls on file descriptor 3 and
// answers on 4 until the calls end. A call it cannot answer is refused, and ends the calls.
#include "prerequisite_server.hpp"

#include "cases/seed.hpp"

#include <algorithm>
#include <cstring>

namespace grader::prerequisites {

namespace {
CallerCases the_caller;
}

const CallerCases& caller() { return the_caller; }

void check_may_call(const char* function)
{
    if (the_caller.anything)
        return;
    auto const& allowed = the_caller.functions;
    if (std::find(allowed.begin(), allowed.end(), function) == allowed.end())
        throw std::runtime_error(std::string(function) + " is not among the functions " + the_caller.dependent +
                                 " may call");
}

void check_pixel(glm::ivec2 pixel, const char* function)
{
    if (the_caller.anything)
        return;
    auto const& allowed = the_caller.pixels;
    if (std::find(allowed.begin(), allowed.end(), pixel) == allowed.end())
        throw std::runtime_error(std::string(function) + ": (" + std::to_string(pixel.x) + ", " + std::to_string(pixel.y) +
                                 ") is no vertex of the triangles " + the_caller.dependent + " is tested on");
}

void check_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, const char* function)
{
    if (the_caller.anything)
        return;
    std::array<glm::vec2, 3> asked = {glm::vec2(a), glm::vec2(b), glm::vec2(c)};
    auto const order = [](glm::vec2 p, glm::vec2 q) { return p.x != q.x ? p.x < q.x : p.y < q.y; };
    std::sort(asked.begin(), asked.end(), order);
    for (std::array<glm::vec2, 3> known : the_caller.triangles) {
        std::sort(known.begin(), known.end(), order);
        if (known == asked)
            return;
    }
    throw std::runtime_error(std::string(function) + ": not a triangle " + the_caller.dependent + " is tested on");
}

void check_positions(const std::vector<glm::vec3>& positions, const char* function)
{
    if (the_caller.anything)
        return;
    auto const near = [](glm::vec3 p, glm::vec3 q) { return glm::length(p - q) <= 1e-4f * (1.0f + glm::length(q)); };
    for (std::vector<glm::vec3> const& points : the_caller.point_sets)
        if (std::all_of(positions.begin(), positions.end(), [&](glm::vec3 p) {
                return std::any_of(points.begin(), points.end(), [&](glm::vec3 q) { return near(p, q); });
            }))
            return;
    throw std::runtime_error(std::string(function) + ": not a mesh of the grids " + the_caller.dependent + " is tested on");
}

// What this server was started for: --for=DEPENDENT, the test program's --seed=N, its tests.
void read_caller(int argc, char** argv)
{
    std::string dependent;
    std::vector<std::string> tests;
    for (int k = 1; k < argc; ++k) {
        std::string const argument = argv[k];
        if (argument.rfind("--for=", 0) == 0)
            dependent = argument.substr(6);
        else if (argument.rfind("--seed=", 0) == 0)
            cases::set_seed(std::stoull(argument.substr(7)));  // before any case is made
        else if (argument.rfind("--", 0) != 0)
            tests.push_back(argument);
    }
    the_caller = caller_cases(dependent, tests);
    the_caller.dependent = dependent;
    the_caller.anything = dependent == "*";
}

}  // namespace grader::prerequisites

namespace {

using namespace grader::prerequisites;

void answer_one(const std::vector<ServedFunction>& served, Reader& in, Writer& out)
{
    std::string const name = in.function();
    for (ServedFunction const& function : served)
        if (name == function.name)
            return function.answer(in, out);
    throw std::runtime_error("no such function: " + name.substr(0, 40));
}

}  // namespace

int main(int argc, char** argv)
{
    try {
        read_caller(argc, argv);
    } catch (std::exception const&) {
        return 2;  // no caller: every call fails, as the test program sees
    }
    std::vector<ServedFunction> const served = served_functions();
    Reader in(3);
    while (true) {
        Writer out;
        try {
            answer_one(served, in, out);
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
