#include "framebuffer.hpp"

#include <stdexcept>
#include <string>

namespace grader {

Framebuffer::Framebuffer(GL& gl, int width, int height, Format format) : gl_(gl), width_(width), height_(height)
{
    gl.GenFramebuffers(1, &framebuffer_);
    gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    gl.GenRenderbuffers(1, &color_);
    gl.BindRenderbuffer(GL_RENDERBUFFER, color_);
    gl.RenderbufferStorage(GL_RENDERBUFFER, format == Format::rgba8 ? GL_RGBA8 : GL_RGBA32F, width, height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    gl.GenRenderbuffers(1, &depth_);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth_);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    GLenum const status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("incomplete framebuffer (status " + std::to_string(status) + ")");
}

Framebuffer::~Framebuffer()
{
    gl_.DeleteRenderbuffers(1, &depth_);
    gl_.DeleteRenderbuffers(1, &color_);
    gl_.DeleteFramebuffers(1, &framebuffer_);
}

void Framebuffer::bind()
{
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    gl_.Viewport(0, 0, width_, height_);
}

std::vector<std::uint8_t> Framebuffer::read_rgba8()
{
    bind();
    std::vector<std::uint8_t> bottom_up(std::size_t(width_) * height_ * 4);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
    std::vector<std::uint8_t> top_down(bottom_up.size());
    std::size_t const row = std::size_t(width_) * 4;
    for (int y = 0; y < height_; ++y)
        std::copy_n(bottom_up.begin() + std::ptrdiff_t((height_ - 1 - y) * row), row, top_down.begin() + std::ptrdiff_t(y * row));
    return top_down;
}

std::vector<float> Framebuffer::read_rgba32f()
{
    bind();
    std::vector<float> pixels(std::size_t(width_) * height_ * 4);
    gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, pixels.data());
    return pixels;
}

}  // namespace grader
