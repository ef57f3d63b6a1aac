#version 330 core
// Renders of the parallax exercise: the square [-1, 1]^2 of the plane z = 0, its tangent frame
// the world's (T = x, B = y, N = z), its uv repeating the bricks `uv_repeat` times.
uniform mat4 view;
uniform mat4 projection;
uniform float uv_repeat;

out vec3 world_position;
out vec2 uv;

void main()
{
    const vec2 corners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
    vec2 p = corners[gl_VertexID];
    world_position = vec3(p, 0.0);
    uv = (p * 0.5 + 0.5) * uv_repeat;
    gl_Position = projection * view * vec4(world_position, 1.0);
}
