// Hull faces of BSP cells (world space) with their plane and the mesh whose surface the
// face lies on (-1: none), for the cell raycaster's exit and march passes.
layout(location = 0) in vec3 a_world;
layout(location = 1) in vec4 a_plane; // outward (n, w): dot(n, p) + w = 0 on the face
layout(location = 2) in float a_mesh;
uniform mat4 u_view_proj;
flat out vec4 v_plane;
flat out int v_mesh;

void main() {
    v_plane = a_plane;
    v_mesh = int(a_mesh);
    gl_Position = u_view_proj * vec4(a_world, 1.0);
}
