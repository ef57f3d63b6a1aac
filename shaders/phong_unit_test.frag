#version 330 core
// GLSL unit tests of the phong exercise: the function named by `function` is called on the
// case's arguments, and the result is written to a floating-point target, one pixel per case.
#include "phong.glsl"

uniform int function;  // 0 phong, 1 attenuation, 2 fog, 3 toon
uniform vec3 arg_N;
uniform vec3 arg_L;
uniform vec3 arg_V;
uniform vec3 arg_light_color;
uniform vec3 arg_albedo;
uniform float arg_ka;
uniform float arg_kd;
uniform float arg_ks;
uniform float arg_shininess;
uniform float arg_distance;
uniform float arg_limit;  // d_att or d_fog
uniform vec3 arg_color;
uniform vec3 arg_fog_color;
uniform float arg_levels;

layout(location = 0) out vec4 result;  // at 0 explicitly: another output there fails to link

void main()
{
    if (function == 0)
        result = vec4(phong(arg_N, arg_L, arg_V, arg_light_color, arg_albedo, arg_ka, arg_kd, arg_ks, arg_shininess), 1.0);
    else if (function == 1)
        result = vec4(attenuation(arg_distance, arg_limit), 0.0, 0.0, 1.0);
    else if (function == 2)
        result = vec4(fog(arg_color, arg_distance, arg_limit, arg_fog_color), 1.0);
    else
        result = vec4(toon(arg_color, arg_levels), 1.0);
}
