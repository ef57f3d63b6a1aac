#version 330 core
// The viewer: an image over the whole window.
out vec2 uv;
void main()
{
    vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    uv = vec2(corner.x + 1.0, 1.0 - corner.y) * 0.5;  // the image's row 0 is its top
    gl_Position = vec4(corner, 0.0, 1.0);
}
