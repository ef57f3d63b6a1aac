#version 330 core
uniform vec3 color;
layout(location = 0) out vec4 fragment_color;
void main()
{
    fragment_color = vec4(color, 1.0);
}
