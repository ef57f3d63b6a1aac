#version 330 core
// Renders of the parallax exercise: the bricks' colour and height read at the student's
// displaced uv, darker where lower.
uniform sampler2D height_map;
#include "parallax.glsl"

uniform sampler2D color_map;
uniform vec3 eye;
uniform int method;  // 0 parallax_uv, 1 steep_parallax_uv
uniform float height_scale;
uniform int steps;

in vec3 world_position;
in vec2 uv;

layout(location = 0) out vec4 fragment_color;  // at 0 explicitly: another output there fails to link

void main()
{
    vec3 V_tangent = normalize(eye - world_position);  // the plane's tangent frame is the world's
    vec2 p = method == 0 ? parallax_uv(uv, V_tangent, height_scale) : steep_parallax_uv(uv, V_tangent, height_scale, steps);
    float h = texture(height_map, p).r;
    fragment_color = vec4(texture(color_map, p).rgb * (0.4 + 0.6 * h), 1.0);
}
