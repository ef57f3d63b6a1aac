// GLSL programs made of the harness's shaders (shaders/) and the student's functions
// (exercises/shaders/NAME.glsl), with the compiler's messages mapped back to the files.
//
// A harness shader names the files it needs with lines `#include "NAME.glsl"` (GLSL has no
// include): each is pasted in its place between `#line N*100000+1 N` and `#line K 0`, N
// numbering the files, so that the driver's messages ("N:LINE(COL): error: ...") say which file
// and line. The file is in the line number too: Mesa gives some warnings (those of its later
// passes, "used uninitialized") the right line but source number 0.
#pragma once

#include "gl_functions.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace grader {

struct ShaderMessage {
    std::string file;  // phong.glsl, or the harness's shader
    int line = 0;
    int column = 0;
    std::string severity;  // error, warning
    std::string message;
};

struct ShaderPart {
    std::string file, text;
};

struct ShaderSource {
    std::string text;
    std::vector<std::string> files;  // files[N]: the file of source-string number N
    std::vector<ShaderPart> harness_parts;  // the harness's own text: the shader's lines but its includes, its files
    std::vector<ShaderPart> student_parts;  // the student's files pasted in (gl/student_shader_check.hpp)
};

inline constexpr int lines_per_file = 100000;  // file N's line L is numbered N * lines_per_file + L

// Reads `name` from harness_dir and resolves its includes: the student's files from
// student_dir (those in student_files), the others from harness_dir. Throws std::runtime_error
// naming a missing file.
ShaderSource assemble_shader(const std::string& name, const std::filesystem::path& harness_dir,
                             const std::filesystem::path& student_dir, const std::vector<std::string>& student_files);

// The driver's log read into messages (Mesa's "N:LINE(COL): error: ..." and NVIDIA's
// "N(LINE) : error C0000: ..."); lines it cannot read are kept as messages without a line.
std::vector<ShaderMessage> parse_shader_log(const std::string& log, const std::vector<std::string>& files);

struct ProgramBuild {
    GLuint program = 0;  // 0 when it did not compile or link
    std::vector<ShaderMessage> messages;
    std::string log;  // the raw logs, for what parse_shader_log could not read
};

// Compiled and linked, unless a student's file in them is refused (gl/student_shader_check.hpp):
// then no program, and the refusals as its messages.
ProgramBuild build_program(GL& gl, const ShaderSource& vertex, const ShaderSource& fragment);

}  // namespace grader
