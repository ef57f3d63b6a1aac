// Phong written differently from solutions/: GLSL's reflect() and clamp(), the power through
// exp and log, the fog through mix(), toon through fract(). Correct, and not the same arithmetic.

vec3 phong(vec3 N, vec3 L, vec3 V, vec3 light_color, vec3 albedo, float ka, float kd, float ks, float shininess)
{
    float diffuse = clamp(dot(N, L), 0.0, 1.0);
    vec3 u_r = reflect(-L, N);
    float alignment = max(dot(u_r, V), 0.0);
    float specular = 0.0;
    if (dot(N, L) > 0.0 && alignment > 0.0)
        specular = exp(shininess * log(alignment));
    return light_color * (albedo * (ka + kd * diffuse) + ks * specular);
}

float attenuation(float distance, float d_att)
{
    return clamp(1.0 - distance / d_att, 0.0, 1.0);
}

vec3 fog(vec3 color, float distance, float d_fog, vec3 fog_color)
{
    return mix(color, fog_color, clamp(distance / d_fog, 0.0, 1.0));
}

vec3 toon(vec3 color, float levels)
{
    vec3 scaled = color * levels;
    return (scaled - fract(scaled)) / levels;
}
