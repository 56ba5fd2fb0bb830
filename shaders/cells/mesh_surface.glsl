// The colour a mesh surface adds where a ray crosses it (DESIGN.md §1 "Geometry"): the
// mesh colour shaded with the face's flat normal (two-sided headlight, so only
// nv = |n . v| matters), premultiplied by the mesh opacity. Needs common/shading.glsl.
// Defines NUM_MESHES (0..).
//
// A face crossing travels between passes as one float: -1 for none, else
// mesh + 0.5 * facing(n, v) (mesh index and facing in [0, 1], 1e-4 apart at worst).
float encode_surface(int mesh, vec3 normal, vec3 view_dir) {
    return mesh < 0 ? -1.0 : float(mesh) + 0.5 * facing(normal, view_dir);
}

#if NUM_MESHES > 0
uniform vec4 u_mesh_material[NUM_MESHES]; // rgb, opacity
uniform vec4 u_mesh_shading[NUM_MESHES];  // ambient, diffuse, specular, shininess
uniform int u_mesh_shaded[NUM_MESHES];    // 1: shading on

// Premultiplied colour of an encoded crossing (none: 0).
vec4 surface_color(float code) {
    if (code < 0.0)
        return vec4(0.0);
    const int mesh = int(floor(code));
    const float nv = min(2.0 * fract(code), 1.0);
    const vec4 m = u_mesh_material[mesh];
    const vec3 rgb = u_mesh_shaded[mesh] != 0 ? shade_facing(u_mesh_shading[mesh], m.rgb, nv) : m.rgb;
    return vec4(rgb * m.a, m.a);
}
#else
vec4 surface_color(float code) {
    return vec4(0.0);
}
#endif
