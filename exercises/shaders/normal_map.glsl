// Exercise 8 — tangent space, the GLSL half (notes, section 3.2). Fill in normal_from_map.
// Pasted into the harness's shaders: write functions only, no #version, uniforms or main.

// The normal in world space for a normal-map texel: rgb in [0, 1]^3 encodes the tangent-space
// normal n_tangent = 2 rgb - 1; the result is TBN n_tangent, normalised (TBN's columns are T, B, N).
vec3 normal_from_map(mat3 TBN, vec3 rgb)
{
    // TODO
    return vec3(0.0);
}
