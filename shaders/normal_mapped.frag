#version 330 core
// The tangent_space exercise's renders: the bricks' normal map read through the student's
// normal_from_map(), in the frame of the student's vertex tangents (B = w * cross(N, T)).
#include "normal_map.glsl"
#include "mesh_lighting.glsl"

uniform sampler2D color_map;
uniform sampler2D normal_map;

in vec3 world_position;
in vec3 world_normal;
in vec2 fragment_uv;
in vec4 world_tangent;

layout(location = 0) out vec4 fragment_color;  // at 0 explicitly: another output there fails to link

void main()
{
    vec3 N = normalize(world_normal);
    vec3 T = normalize(world_tangent.xyz - dot(world_tangent.xyz, N) * N);
    vec3 B = world_tangent.w * cross(N, T);
    vec3 n = normal_from_map(mat3(T, B, N), texture(normal_map, fragment_uv).rgb);
    fragment_color = vec4(lit(texture(color_map, fragment_uv).rgb, n, world_position), 1.0);
}
