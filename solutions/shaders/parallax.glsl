// Exercise 9 — parallax mapping: the reference solution.

vec2 parallax_uv(vec2 uv, vec3 V_tangent, float height_scale)
{
    float h = texture(height_map, uv).r;
    return uv + h * height_scale * V_tangent.xy / max(V_tangent.z, 0.1);
}

vec2 steep_parallax_uv(vec2 uv, vec3 V_tangent, float height_scale, int steps)
{
    vec2 top = height_scale * V_tangent.xy / max(V_tangent.z, 0.1);  // the offset at t = 1
    float dt = 1.0 / float(steps);

    float t_previous = 1.0;
    float above_previous = 1.0 - texture(height_map, uv + top).r;  // t - h: > 0 in the air
    if (above_previous <= 0.0)
        return uv + top;
    for (int k = 1; k <= steps; ++k) {
        float t = 1.0 - float(k) * dt;
        float above = t - texture(height_map, uv + t * top).r;
        if (above <= 0.0) {
            // the crossing between the last two samples, where t - h is 0 on the line between them
            float t_hit = t_previous + above_previous / (above_previous - above) * (t - t_previous);
            return uv + t_hit * top;
        }
        t_previous = t;
        above_previous = above;
    }
    return uv;
}
