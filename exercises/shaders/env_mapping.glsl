// Exercise 10 — Environment mapping (notes, section 3.2: skybox and environment mapping). Fill in
// the three functions. This file is pasted into the harness's shaders after their #version line:
// write functions only, with no #version, uniforms or main.
// Grade it with: build/grader grade --exercise env_mapping
//
// The conventions: I is the direction from the eye towards the surface point (the notes' -V),
// N the surface's normal; neither is normalised by the caller. A result is a unit vector, or
// vec3(0.0) where there is none. Where I or N has zero length there is none.

// The mirror direction of I about the surface: r = i - 2 (n.i) n, with i = normalize(I) and
// n = normalize(N) (the notes' reflect(-V, N)). The side N points to does not change it.
vec3 reflected_direction(vec3 I, vec3 N)
{
    // TODO
    return vec3(0.0);
}

// The direction of I refracted through the surface (Snell: n1 sin(theta1) = n2 sin(theta2)),
// eta = n1 / n2, from the eye's medium into the other one (air into glass: 1.0 / 1.5; glass into
// air: 1.5). N may point to either side: the normal that counts faces the eye (n.i < 0).
// With c = -n.i and k = 1 - eta^2 (1 - c^2): t = eta i + (eta c - sqrt(k)) n.
// Total internal reflection (k < 0: no refracted ray), or eta <= 0: vec3(0.0).
vec3 refracted_direction(vec3 I, vec3 N, float eta)
{
    // TODO
    return vec3(0.0);
}

// The direction a skybox is looked up in for a pixel. ndc: the pixel's centre in normalised
// device coordinates (x and y in [-1, 1]); inverse_view_projection: the inverse of projection *
// view_rotation, the view matrix without its translation (the skybox is centred on the eye). The
// unit direction, in world coordinates, from the eye through the pixel: the point of the far
// plane (depth 1) under the pixel, brought back by the inverse matrix (and its w).
vec3 skybox_direction(vec2 ndc, mat4 inverse_view_projection)
{
    // TODO
    return vec3(0.0);
}
