// The functions the prerequisite server answers (prerequisite_wire.hpp), each exercise that others
// build on giving its own (NAME_prerequisite_server.cpp in its folder).
#pragma once

#include "prerequisite_wire.hpp"

#include <vector>

namespace grader::prerequisites {

struct ServedFunction {
    const char* name;                        // as the call names it
    void (*answer)(Reader& call, Writer& answer);  // reads the arguments, writes `answered` and the result
};

// Every exercise's (prerequisite_registry.cpp, made by CMake from the declarations).
std::vector<ServedFunction> served_functions();

}  // namespace grader::prerequisites
