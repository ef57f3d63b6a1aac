#version 330 core
// Meshes computed by the student's C++ (normals, uv_grid, tangent_space), drawn by the harness.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 tangent;  // w: the handedness

uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;

out vec3 world_position;
out vec3 world_normal;
out vec2 fragment_uv;
out vec4 world_tangent;

void main()
{
    vec4 p = model * vec4(position, 1.0);
    world_position = p.xyz;
    world_normal = mat3(transpose(inverse(model))) * normal;
    world_tangent = vec4(mat3(model) * tangent.xyz, tangent.w);
    fragment_uv = uv;
    gl_Position = projection * view * p;
}
