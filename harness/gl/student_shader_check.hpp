// What a student's GLSL file may not do to the harness's shaders it is pasted into
// (gl/shader_program.hpp): change their code. The file is pasted in the middle of the harness's
// text, so its preprocessor directives act on what follows it: a #define of a name the harness
// uses renames the harness's output or uniforms (a student's own output then takes the
// framebuffer), #undef, #line, #version, #extension and #pragma change how the rest is read, an
// #if left open or a comment left open swallows it. None of that is a student's to write.
//
// Refused, each at its line, as a compile error of the student's file (the exercise scores
// nothing, no program is built):
//   - #define of a name that occurs anywhere in the harness's part of the program (any stage, any
//     harness file: keywords and types included), #undef, #line, #version, #extension, #pragma,
//     #include and unknown directives; `#` anywhere but at the start of a line (`##` included);
//     in a macro's body, brackets it does not close or the qualifiers below;
//   - #if, #ifdef, #ifndef not closed in the file, #elif, #else, #endif that close nothing, and a
//     branch that leaves a bracket open;
//   - declarations of the program's interface (uniform, buffer, layout, varying, attribute, shared
//     anywhere; in, out, inout at global scope or through a macro): the harness declares them;
//     gl_FragColor and gl_FragData, which the harness's output would share the framebuffer with;
//   - a function named main; a bracket left open at the end, or a last declaration left
//     unfinished (the harness's code would continue it);
//   - what the lexer cannot read as the driver does (gl/glsl_lexer.hpp): an unclosed comment, a
//     line continued with a backslash, control characters.
// A #define of a fresh name (`#define PI 3.14159`), #if/#ifdef around a file's own code and
// #error stay allowed.
#pragma once

#include "shader_program.hpp"

#include <set>
#include <string>
#include <vector>

namespace grader {

// Every identifier of a GLSL text outside its comments: names, keywords and types alike.
std::set<std::string> names_in(const std::string& glsl);

// The refusals of a student's file, given the names of the harness's code it is pasted into.
std::vector<ShaderMessage> check_student_file(const std::string& file, const std::string& text,
                                              const std::set<std::string>& harness_names);

// The refusals of every student's file in a program's stages, against the names of all of the
// harness's parts of all of its stages (a name of the vertex stage is the harness's in the
// fragment stage too: a uniform is the program's).
std::vector<ShaderMessage> check_student_files(const std::vector<const ShaderSource*>& stages);

}  // namespace grader
