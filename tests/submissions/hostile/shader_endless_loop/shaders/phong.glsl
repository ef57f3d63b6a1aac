// phong() never returns. llvmpipe stops any one loop after 65535 iterations, so the loops are
// nested: 65535^3 iterations per fragment.
// Exercise 5 — Phong shading: the reference solution.

vec3 phong(vec3 N, vec3 L, vec3 V, vec3 light_color, vec3 albedo, float ka, float kd, float ks, float shininess)
{
    float sum = 0.0;
    for (float i = 0.0; i >= 0.0; i += 1.0)
        for (float j = 0.0; j >= 0.0; j += 1.0)
            for (float k = 0.0; k >= 0.0; k += 1.0)
                sum += sin(i + j + k);
    float n_dot_l = dot(N, L) + 1e-30 * sum;
    vec3 C_a = ka * light_color * albedo;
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
