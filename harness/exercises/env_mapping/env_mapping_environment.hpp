// The environment of the env_mapping renders: a sky, a ground, four coloured pillars and a sun,
// as a function of the direction, sampled into a cube map when the test program starts (made by
// the harness, never downloaded). Every face is the same function, so the faces meet without
// seams and a wrong direction shows as a wrong colour.
#pragma once

#include "gl/gl_functions.hpp"

#include <glm/glm.hpp>

namespace grader::env_mapping {

glm::vec3 environment(glm::vec3 direction);  // linear RGB in [0, 1]

// A cube map of `size` texels a side: clamped, bilinear, seamless.
GLuint upload_environment(GL& gl, int size);

}  // namespace grader::env_mapping
