#version 330 core
// GLSL unit tests of the parallax exercise, one pixel per case, over the harness's height map.
uniform sampler2D height_map;
#include "parallax.glsl"

uniform int function;  // 0 parallax_uv, 1 steep_parallax_uv
uniform vec2 arg_uv;
uniform vec3 arg_V;
uniform float arg_height_scale;
uniform int arg_steps;

layout(location = 0) out vec4 result;  // at 0 explicitly: another output there fails to link

void main()
{
    vec2 uv = function == 0 ? parallax_uv(arg_uv, arg_V, arg_height_scale)
                            : steep_parallax_uv(arg_uv, arg_V, arg_height_scale, arg_steps);
    result = vec4(uv, 0.0, 1.0);
}
