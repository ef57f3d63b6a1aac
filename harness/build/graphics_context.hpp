#pragma once

#include <string>

namespace grader {

// The OpenGL context a GLSL exercise was compiled and run on, for the report.
struct GraphicsContext {
    std::string backend;   // EGL surfaceless, EGL device, OSMesa
    std::string renderer;  // llvmpipe (LLVM 15.0.6, 256 bits), or the GPU
    std::string version;
};

}  // namespace grader
