// Exercise 5 — Phong shading (notes, section 2.4). Fill in the four functions.
// This file is pasted into the harness's shaders (shaders/render.vert, render.frag, ...) after
// their #version line: write functions only, with no #version, uniforms or main.
// Grade it with: build/grader grade --exercise phong

// C = Ca + Cd + Cs, as in the notes:
//   Ca = ka Cl Co,   Cd = kd (n.u_l)+ Cl Co,   Cs = ks (u_r.u_v)+^shininess Cl,
//   u_r = 2 (u_l.n) n - u_l, with Cl = light_color, Co = albedo, n = N, u_l = L, u_v = V.
// N, L and V are unit vectors; L and V point away from the surface; shininess >= 1.
// One guard the notes leave out: the specular term is 0 where n.u_l <= 0 (as printed, the
// formula puts a highlight on the side the light does not reach).
vec3 phong(vec3 N, vec3 L, vec3 V, vec3 light_color, vec3 albedo, float ka, float kd, float ks, float shininess)
{
    // TODO
    return vec3(0.0);
}

// The notes' linear attenuation factor: 1 - min(distance / d_att, 1).
float attenuation(float distance, float d_att)
{
    // TODO
    return 0.0;
}

// The notes' fog: (1 - gamma) color + gamma fog_color, with gamma = min(distance / d_fog, 1).
vec3 fog(vec3 color, float distance, float d_fog, vec3 fog_color)
{
    // TODO
    return vec3(0.0);
}

// The notes' toon shading: floor(color * levels) / levels.
vec3 toon(vec3 color, float levels)
{
    // TODO
    return vec3(0.0);
}
