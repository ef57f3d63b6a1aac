// The functions of the image module (grader_png.so, png_module.cpp), looked up with dlsym.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

extern "C" {
// Reads an image file into 8-bit RGBA, row 0 at the top (alpha 255 when the file has none).
bool grader_png_read(const char* path, int* width, int* height, std::vector<std::uint8_t>* rgba, std::string* error);
// Writes 8-bit RGBA, row 0 at the top, as PNG.
bool grader_png_write(const char* path, int width, int height, const std::uint8_t* rgba, std::string* error);
}
