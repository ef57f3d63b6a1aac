#version 330 core
// Renders of the phong exercise: the vertex stage. Flat shading evaluates the student's
// phong() once per face (at its centre, with its normal); Gouraud once per vertex.
#include "phong.glsl"
#include "lighting.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 face_center;
layout(location = 3) in vec3 face_normal;

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform int shading;  // 0 flat, 1 Gouraud, 2 Phong

out vec3 world_position;
out vec3 world_normal;
out vec3 vertex_color;
flat out vec3 face_color;

void main()
{
    vec4 p = model * vec4(position, 1.0);
    world_position = p.xyz;
    world_normal = normalize(mat3(model) * normal);  // the scenes' models are rotations and translations
    vertex_color = shading == 1 ? shade(world_position, world_normal) : vec3(0.0);
    face_color = shading == 0 ? shade((model * vec4(face_center, 1.0)).xyz, normalize(mat3(model) * face_normal)) : vec3(0.0);
    gl_Position = projection * view * p;
}
