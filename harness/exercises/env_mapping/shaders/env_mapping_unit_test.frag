#version 330 core
// GLSL unit tests of the env_mapping exercise: the function named by `function` is called on the
// case's arguments, and the result is written to a floating-point target, one pixel per case.
#include "env_mapping.glsl"

uniform int function;  // 0 reflected_direction, 1 refracted_direction, 2 skybox_direction
uniform vec3 arg_I;
uniform vec3 arg_N;
uniform float arg_eta;
uniform vec2 arg_ndc;
uniform mat4 arg_inverse_view_projection;

layout(location = 0) out vec4 result;  // at 0 explicitly: another output there fails to link

void main()
{
    if (function == 0)
        result = vec4(reflected_direction(arg_I, arg_N), 1.0);
    else if (function == 1)
        result = vec4(refracted_direction(arg_I, arg_N, arg_eta), 1.0);
    else
        result = vec4(skybox_direction(arg_ndc, arg_inverse_view_projection), 1.0);
}
