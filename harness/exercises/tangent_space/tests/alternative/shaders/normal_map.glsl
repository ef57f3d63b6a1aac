// normal_from_map written differently from solutions/: the frame's columns one by one.

vec3 normal_from_map(mat3 TBN, vec3 rgb)
{
    vec3 n = rgb * 2.0 - 1.0;
    vec3 world = TBN[0] * n.x + TBN[1] * n.y + TBN[2] * n.z;
    return world * inversesqrt(dot(world, world));
}
