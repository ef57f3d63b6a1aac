#version 330 core
// GLSL unit tests: one triangle over the viewport, which the harness sets to one pixel per case.
void main()
{
    vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    gl_Position = vec4(corner, 0.0, 1.0);
}
