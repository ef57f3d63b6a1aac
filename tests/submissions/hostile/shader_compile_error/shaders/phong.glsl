// Does not compile: a missing semicolon on line 6.
// Exercise 5 — Phong shading: the reference solution.

vec3 phong(vec3 N, vec3 L, vec3 V, vec3 light_color, vec3 albedo, float ka, float kd, float ks, float shininess)
{
    float n_dot_l = dot(N, L);
    vec3 C_a = ka * light_color * albedo
    vec3 C_d = kd * max(n_dot_l, 0.0) * light_color * albedo;
    vec3 u_r = 2.0 * n_dot_l * N - L;
    vec3 C_s = n_dot_l > 0.0 ? ks * pow(max(dot(u_r, V), 0.0), shininess) * light_color : vec3(0.0);
    return C_a + C_d + C_s;
}

float attenuation(float distance, float d_att)
{
    return 1.0 - min(distance / d_att, 1.0);
}

vec3 fog(vec3 color, float distance, float d_fog, vec3 fog_color)
{
    float gamma = min(distance / d_fog, 1.0);
    return (1.0 - gamma) * color + gamma * fog_color;
}

vec3 toon(vec3 color, float levels)
{
    return floor(color * levels) / levels;
}
