#version 330 core
// The background of the sphere renders, with the harness's own lookup direction (so that those
// renders show the student's reflection and refraction only).
uniform samplerCube environment;
uniform mat4 inverse_view_projection;
uniform vec2 target_size;

layout(location = 0) out vec4 color;

void main()
{
    vec2 ndc = 2.0 * gl_FragCoord.xy / target_size - 1.0;
    vec4 p = inverse_view_projection * vec4(ndc, 1.0, 1.0);
    color = vec4(texture(environment, p.xyz / p.w).rgb, 1.0);
}
