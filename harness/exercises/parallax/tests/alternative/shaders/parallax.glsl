// Parallax written differently from solutions/: the march counts down t with a while loop and
// interpolates with mix(); the first-order offset goes through a clamped V. Correct.

vec2 parallax_uv(vec2 uv, vec3 V_tangent, float height_scale)
{
    vec3 V = vec3(V_tangent.xy, max(V_tangent.z, 0.1));
    return uv + (height_scale * texture(height_map, uv).r / V.z) * V.xy;
}

vec2 steep_parallax_uv(vec2 uv, vec3 V_tangent, float height_scale, int steps)
{
    vec2 along = V_tangent.xy * (height_scale / max(V_tangent.z, 0.1));
    float t = 1.0;
    float gap = t - texture(height_map, uv + along).r;
    if (gap <= 0.0)
        return uv + along;
    int k = 0;
    while (k < steps) {
        ++k;
        float t_next = 1.0 - float(k) / float(steps);
        float gap_next = t_next - texture(height_map, uv + t_next * along).r;
        if (gap_next <= 0.0)
            return uv + mix(t, t_next, gap / (gap - gap_next)) * along;
        t = t_next;
        gap = gap_next;
    }
    return uv;
}
