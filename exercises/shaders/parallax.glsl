// Exercise 9 — parallax mapping (notes, section 3.2). Fill in the two functions.
// Pasted into the harness's shaders after `uniform sampler2D height_map;` (h in [0, 1], read
// with texture(height_map, uv).r): write functions only, no #version, uniforms or main.
// Grade it with: build/grader grade --exercise parallax
//
// The convention (CONTRACT.md, 9): the polygon is the base of the relief, which rises to
// h * height_scale towards the viewer; V_tangent is the unit vector from the surface to the
// eye in tangent space. Along the eye ray, the point at height t (in height_scale units) is at
// uv + t * height_scale * V_tangent.xy / V_tangent.z.
//
// Grazing views: V_tangent.z goes to 0 and the division blows up. Divide by
// max(V_tangent.z, 0.1) instead, in both functions: the tests at grazing angles expect exactly
// that clamp.

// The notes' first-order offset: uv + h(uv) * height_scale * V_tangent.xy / V_tangent.z.
vec2 parallax_uv(vec2 uv, vec3 V_tangent, float height_scale)
{
    // TODO
    return vec2(0.0);
}

// March the ray from where it enters the relief (t = 1) down to the base (t = 0) in `steps`
// equal steps; stop at the first sample at or below the height field (t <= h), and interpolate
// linearly between the last two samples where t - h changes sign. Beware the notes' loop: it
// walks up from the base and finds the crossing nearest the base, which the relief may hide.
vec2 steep_parallax_uv(vec2 uv, vec3 V_tangent, float height_scale, int steps)
{
    // TODO
    return vec2(0.0);
}
