// Exercise 8 — tangent space, the GLSL half: the reference solution.

vec3 normal_from_map(mat3 TBN, vec3 rgb)
{
    vec3 n_tangent = 2.0 * rgb - vec3(1.0);
    return normalize(TBN * n_tangent);
}
