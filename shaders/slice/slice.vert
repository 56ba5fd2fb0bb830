// Proxy geometry of the cell slicer (world space): slab polygons, mesh faces and the
// saturation mask's footprints, each vertex with one flat payload for its fragment shader.
layout(location = 0) in vec3 a_world;
layout(location = 1) in vec4 a_data; // slab polygons: (slab k, 0, 0, 0); mesh faces:
                                     // (outward unit normal, mesh index)
uniform mat4 u_view_proj;
flat out vec4 v_data;

void main() {
    v_data = a_data;
    gl_Position = u_view_proj * vec4(a_world, 1.0);
}
