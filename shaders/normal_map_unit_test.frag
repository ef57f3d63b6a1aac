#version 330 core
// GLSL unit test of the tangent_space exercise: normal_from_map on the case's frame and texel.
#include "normal_map.glsl"

uniform vec3 arg_T;
uniform vec3 arg_B;
uniform vec3 arg_N;
uniform vec3 arg_rgb;

layout(location = 0) out vec4 result;  // at 0 explicitly: another output there fails to link

void main()
{
    result = vec4(normal_from_map(mat3(arg_T, arg_B, arg_N), arg_rgb), 1.0);
}
