// Exercise 10 — Environment mapping: the reference solution.

vec3 reflected_direction(vec3 I, vec3 N)
{
    if (dot(I, I) == 0.0 || dot(N, N) == 0.0)
        return vec3(0.0);
    vec3 i = normalize(I);
    vec3 n = normalize(N);
    return normalize(i - 2.0 * dot(n, i) * n);
}

vec3 refracted_direction(vec3 I, vec3 N, float eta)
{
    if (dot(I, I) == 0.0 || dot(N, N) == 0.0 || eta <= 0.0)
        return vec3(0.0);
    vec3 i = normalize(I);
    vec3 n = normalize(N);
    if (dot(n, i) > 0.0)
        n = -n;
    float c = -dot(n, i);
    float k = 1.0 - eta * eta * (1.0 - c * c);
    if (k < 0.0)
        return vec3(0.0);
    return normalize(eta * i + (eta * c - sqrt(k)) * n);
}

vec3 skybox_direction(vec2 ndc, mat4 inverse_view_projection)
{
    vec4 p = inverse_view_projection * vec4(ndc, 1.0, 1.0);
    return normalize(p.xyz / p.w);
}
