// eclairage de Phong (TP 5)

vec3 toon(vec3 c, float n)
{
    vec3 s = c * n;
    return (s - fract(s)) / n;
}

float attenuation(float d, float dmax)
{
    return clamp(1.0 - d / dmax, 0.0, 1.0);
}

vec3 phong(vec3 N, vec3 L, vec3 V, vec3 light_color, vec3 albedo, float ka, float kd, float ks, float shininess)
{
    vec3 r = reflect(-L, N);
    float lambert = clamp(dot(N, L), 0.0, 1.0);
    float cos_a = max(dot(r, V), 0.0);
    float spec = 0.0;
    if (dot(N, L) > 0.0 && cos_a > 0.0)
        spec = exp(shininess * log(cos_a));   // pow, autrement
    return light_color * (albedo * (ka + kd * lambert) + ks * spec);
}

vec3 fog(vec3 col, float d, float d_fog, vec3 fog_color)
{
    return mix(col, fog_color, clamp(d / d_fog, 0.0, 1.0));
}
