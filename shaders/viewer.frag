#version 330 core
in vec2 uv;
uniform sampler2D image;
layout(location = 0) out vec4 color;
void main()
{
    color = texture(image, uv);
}
