#version 330 core
// Renders of the phong exercise: the fragment stage. Phong shading evaluates the student's
// phong() per fragment with the interpolated normal; toon and fog apply to every mode.
#include "phong.glsl"
#include "lighting.glsl"

in vec3 world_position;
in vec3 world_normal;
in vec3 vertex_color;
flat in vec3 face_color;

uniform int shading;      // 0 flat, 1 Gouraud, 2 Phong
uniform float toon_levels;  // 0: no toon shading
uniform float fog_distance; // 0: no fog
uniform vec3 fog_color;

layout(location = 0) out vec4 fragment_color;  // at 0 explicitly: another output there fails to link

void main()
{
    vec3 color = shading == 0 ? face_color : shading == 1 ? vertex_color : shade(world_position, normalize(world_normal));
    if (toon_levels > 0.0)
        color = toon(color, toon_levels);
    if (fog_distance > 0.0)
        color = fog(color, length(world_position - eye), fog_distance, fog_color);
    fragment_color = vec4(color, 1.0);
}
