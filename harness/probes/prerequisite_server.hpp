// The functions the prerequisite server answers (prerequisite_wire.hpp), each exercise that others
// build on giving its own (NAME_prerequisite_server.cpp in its folder).
#pragma once

#include "prerequisite_wire.hpp"

#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace grader::prerequisites {

struct ServedFunction {
    const char* name;                        // as the call names it
    void (*answer)(Reader& call, Writer& answer);  // reads the arguments, writes `answered` and the result
};

// Every exercise's (prerequisite_registry.cpp, made by CMake from the declarations).
std::vector<ServedFunction> served_functions();

// The server is an oracle of the references for the cases of the dependent's tests it serves, and
// for nothing else: a call that a dependent's correct code would not make on those cases is
// refused. Else the student's scanline could ask the reference bresenham for the lines of the
// bresenham tests, and hand the answers to the student's bresenham through any channel between
// two programs, even two that never run at once (the page cache of a file both may read: red team).
// Made at start, from the dependent's cases for the tests and the seed it was started with
// (NAME_prerequisite_calls.cpp in the dependent's folder).
struct CallerCases {
    std::string dependent;                           // the exercise whose program calls
    bool anything = false;                           // the charts' measurements (--for=*: unconfined, not graded)
    std::vector<std::string> functions;              // the functions it may call
    std::vector<glm::ivec2> pixels;                  // the points its pixels' calls may name (scanline's vertices)
    std::vector<std::array<glm::vec2, 3>> triangles; // the triangles its calls may name, in the plane
    std::vector<std::vector<glm::vec3>> point_sets;  // the points a mesh's positions may be (uv_grid's grids)
};
const CallerCases& caller();  // the caller of this server
// The cases of `dependent` for `tests` (the seed set), from its NAME_prerequisite_calls.cpp
// (prerequisite_registry.cpp); none for an exercise that calls nothing.
CallerCases caller_cases(const std::string& dependent, const std::vector<std::string>& tests);
void read_caller(int argc, char** argv);

// Refuses (throws) a call of `function`, unless the caller may make it.
void check_may_call(const char* function);
void check_pixel(glm::ivec2 pixel, const char* function);                            // one of `pixels`
void check_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, const char* function);  // one of `triangles`, any order
void check_positions(const std::vector<glm::vec3>& positions, const char* function);  // each a point of one set

}  // namespace grader::prerequisites
