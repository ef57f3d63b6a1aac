#version 330 core
// The skybox, drawn by a triangle over the whole target: each pixel looks the environment up in
// the direction the student's skybox_direction gives.
#include "env_mapping.glsl"

uniform samplerCube environment;
uniform mat4 inverse_view_projection;
uniform vec2 target_size;

layout(location = 0) out vec4 color;  // at 0 explicitly: another output there fails to link

void main()
{
    vec2 ndc = 2.0 * gl_FragCoord.xy / target_size - 1.0;
    color = vec4(texture(environment, skybox_direction(ndc, inverse_view_projection)).rgb, 1.0);
}
