// `grader references`: the reference renders, made from solutions/shaders with the harness's
// test program, written as DIR/EXERCISE/TEST.png (by default reference_images/, committed).
#pragma once

#include "toolchain/toolchain.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace grader {

struct ReferenceImage {
    std::string exercise, test;
    std::filesystem::path file;
    bool changed = false;  // its pixels differ from the file that was there (or there was none)
};

struct ReferenceRun {
    std::vector<ReferenceImage> images;
    std::string renderer;  // what rendered them
};

// Throws std::runtime_error when the reference shaders do not render.
ReferenceRun make_reference_images(const Toolchain& toolchain, const std::vector<std::string>& exercises,
                                   const std::filesystem::path& folder);

}  // namespace grader
