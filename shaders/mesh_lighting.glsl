// The harness's own shading of meshes (not the phong exercise's): ambient, diffuse and a
// Blinn highlight from one white light. A zero normal gets the ambient term only.
uniform vec3 eye;
uniform vec3 light_position;

vec3 lit(vec3 albedo, vec3 n, vec3 p)
{
    vec3 L = normalize(light_position - p);
    vec3 H = normalize(L + normalize(eye - p));
    float diffuse = max(dot(n, L), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(n, H), 0.0), 40.0) : 0.0;
    return albedo * (0.2 + 0.75 * diffuse) + vec3(0.25 * specular);
}
