// An offscreen render target with a depth buffer: 8-bit RGBA for renders, 32-bit float RGBA
// for GLSL unit tests (one fragment per case).
#pragma once

#include "gl_functions.hpp"

#include <cstdint>
#include <vector>

namespace grader {

class Framebuffer {
public:
    enum class Format { rgba8, rgba32f };
    Framebuffer(GL& gl, int width, int height, Format format);  // throws std::runtime_error
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    void bind();  // and set the viewport to the whole target
    int width() const { return width_; }
    int height() const { return height_; }
    std::vector<std::uint8_t> read_rgba8();  // row 0 at the top, as in an image file
    std::vector<float> read_rgba32f();       // row 0 at the bottom, as GL numbers them

private:
    GL& gl_;
    int width_, height_;
    GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
};

}  // namespace grader
