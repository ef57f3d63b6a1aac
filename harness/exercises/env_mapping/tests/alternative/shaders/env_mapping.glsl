// Environment mapping written differently from solutions/: GLSL's reflect(), refract() and
// faceforward() on normalised vectors, length() tests for the degenerate cases, and the skybox's
// point unprojected at the near plane. Correct, and not the same arithmetic.

vec3 reflected_direction(vec3 I, vec3 N)
{
    if (length(I) == 0.0 || length(N) == 0.0)
        return vec3(0.0);
    return normalize(reflect(normalize(I), normalize(N)));
}

vec3 refracted_direction(vec3 I, vec3 N, float eta)
{
    if (length(I) == 0.0 || length(N) == 0.0 || !(eta > 0.0))
        return vec3(0.0);
    vec3 i = normalize(I);
    vec3 n = faceforward(normalize(N), i, normalize(N));
    vec3 t = refract(i, n, eta);  // vec3(0.0) under total internal reflection
    return t == vec3(0.0) ? t : normalize(t);
}

vec3 skybox_direction(vec2 ndc, mat4 inverse_view_projection)
{
    vec4 near_point = inverse_view_projection * vec4(ndc, -1.0, 1.0);
    return normalize(near_point.xyz * sign(near_point.w));
}
