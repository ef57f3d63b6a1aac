#version 330 core
// The charts' z-fighting measurement: two planes in view space, 0.1 apart around z = -100,
// tilted so that their depth spans the view, through the student's projection matrix.
uniform mat4 projection;
uniform float offset;  // 0: the near plane, 0.1: the far one

void main()
{
    const vec2 corners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));
    vec2 c = corners[gl_VertexID];
    vec3 p = vec3(60.0 * c.x, 60.0 * c.y, -100.0 - 10.0 * c.y - offset);
    gl_Position = projection * vec4(p, 1.0);
}
