// The scene's lights and material, and the student's phong() summed over the lights (notes
// 2.4, "Lumières multiples"), each light's colour attenuated when the scene asks for it.
#define MAX_LIGHTS 4
uniform int light_count;
uniform vec3 light_position[MAX_LIGHTS];
uniform vec3 light_color[MAX_LIGHTS];
uniform vec3 material_albedo;
uniform float material_ka;
uniform float material_kd;
uniform float material_ks;
uniform float material_shininess;
uniform vec3 eye;
uniform float attenuation_distance;  // 0: no attenuation

vec3 shade(vec3 p, vec3 n)
{
    vec3 u_v = normalize(eye - p);
    vec3 color = vec3(0.0);
    for (int i = 0; i < light_count; ++i) {
        vec3 to_light = light_position[i] - p;
        vec3 C_l = light_color[i];
        if (attenuation_distance > 0.0)
            C_l *= attenuation(length(to_light), attenuation_distance);
        color += phong(n, normalize(to_light), u_v, C_l, material_albedo, material_ka, material_kd, material_ks,
                       material_shininess);
    }
    return color;
}
