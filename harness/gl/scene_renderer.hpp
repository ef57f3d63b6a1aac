// Draws a render test's scene with a built program (shaders/render.vert and render.frag with
// the student's or the reference's functions) into an offscreen image. Used by the test
// program and by the viewer, so both show the same pixels.
#pragma once

#include "gl/gl_functions.hpp"
#include "images/image.hpp"
#include "scenes/scene.hpp"

namespace grader {

// The context must have a vertex array bound.
Image render_scene(GL& gl, GLuint program, const Scene& scene);

}  // namespace grader
