// Setting a program's uniforms by name.
#pragma once

#include "gl/gl_functions.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <string>

namespace grader {

struct Uniforms {
    GL& gl;
    GLuint program;
    GLint at(const std::string& name) { return gl.GetUniformLocation(program, name.c_str()); }
    void set(const std::string& name, int v) { gl.Uniform1i(at(name), v); }
    void set(const std::string& name, float v) { gl.Uniform1f(at(name), v); }
    void set(const std::string& name, glm::vec2 v) { gl.Uniform2fv(at(name), 1, glm::value_ptr(v)); }
    void set(const std::string& name, glm::vec3 v) { gl.Uniform3fv(at(name), 1, glm::value_ptr(v)); }
    void set(const std::string& name, const glm::mat4& m) { gl.UniformMatrix4fv(at(name), 1, GL_FALSE, glm::value_ptr(m)); }
};

}  // namespace grader
