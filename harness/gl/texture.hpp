// Textures made by the harness, uploaded with the notes' filtering and wrapping (section 3.2).
#pragma once

#include "gl/gl_functions.hpp"
#include "images/image.hpp"

#include <vector>

namespace grader {

// An 8-bit RGBA colour texture: repeat, bilinear magnification, trilinear minification over
// its mipmaps.
GLuint upload_color_texture(GL& gl, const Image& image, bool mipmaps = true);

// A one-channel float texture (a height map): repeat, bilinear, no mipmaps — a parallax loop
// samples it in non-uniform control flow, where the derivatives that choose a mipmap level are
// undefined.
GLuint upload_height_texture(GL& gl, int width, int height, const std::vector<float>& values);

}  // namespace grader
