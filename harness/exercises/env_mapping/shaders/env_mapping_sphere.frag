#version 330 core
// A mirror or a glass sphere: the environment looked up in the direction the student's
// reflected_direction or refracted_direction gives (the notes' environment mapping).
#include "env_mapping.glsl"

uniform samplerCube environment;
uniform vec3 eye;
uniform int glass;  // 0: a mirror, 1: glass
uniform float eta;

in vec3 world_position;
in vec3 world_normal;

layout(location = 0) out vec4 color;  // at 0 explicitly: another output there fails to link

void main()
{
    vec3 I = world_position - eye;
    vec3 direction = glass == 1 ? refracted_direction(I, world_normal, eta) : reflected_direction(I, world_normal);
    vec3 tint = glass == 1 ? vec3(0.85, 0.92, 1.0) : vec3(0.95);
    color = vec4(tint * texture(environment, direction).rgb, 1.0);
}
