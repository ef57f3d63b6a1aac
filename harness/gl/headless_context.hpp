// An OpenGL 3.3 core context without a window or a display, for rendering into framebuffers:
// EGL's surfaceless platform first (Mesa: llvmpipe without a GPU, the GPU's driver with one),
// then EGL's device platform (NVIDIA's driver), then OSMesa. GRADER_GL_BACKEND=egl-surfaceless,
// egl-device or osmesa forces one.
#pragma once

#include "gl_functions.hpp"

#include <memory>
#include <string>

namespace grader {

class HeadlessContext {
public:
    // The first backend that gives a 3.3 core context; throws std::runtime_error saying what each
    // backend answered when none does.
    static std::unique_ptr<HeadlessContext> create();
    virtual ~HeadlessContext() = default;

    const std::string& backend() const { return backend_; }  // "EGL surfaceless", "EGL device", "OSMesa"
    std::string renderer() const;                             // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version() const;                              // GL_VERSION
    GL gl;

protected:
    std::string backend_;
};

}  // namespace grader
