#version 330 core
// A mesh lit with its own normals (shading 0), or textured with the checker (shading 1).
#include "mesh_lighting.glsl"

uniform int shading;
uniform vec3 base_color;
uniform sampler2D color_map;

in vec3 world_position;
in vec3 world_normal;
in vec2 fragment_uv;
in vec4 world_tangent;

layout(location = 0) out vec4 fragment_color;

void main()
{
    float length_n = length(world_normal);
    vec3 n = length_n > 0.0 ? world_normal / length_n : vec3(0.0);
    vec3 albedo = shading == 1 ? texture(color_map, fragment_uv).rgb : base_color;
    fragment_color = vec4(lit(albedo, n, world_position), 1.0);
}
