// PNG files, read and written with libpng, in a module (grader_png.so) loaded the first time an
// image is read or written (it was OpenImageIO, which linked into the grader cost every start a
// third of a second, images or not: FACTS.md). Thread-safe.
#pragma once

#include "image.hpp"

#include <filesystem>
#include <string>

namespace grader {

class PngFiles {
public:
    explicit PngFiles(std::filesystem::path module) : module_(std::move(module)) {}
    Image read(const std::filesystem::path& path) const;                     // throws std::runtime_error
    void write(const std::filesystem::path& path, const Image& image) const;  // throws std::runtime_error

private:
    std::filesystem::path module_;
};

}  // namespace grader
