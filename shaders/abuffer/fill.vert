// The A-buffer fill: mesh triangles and volume box faces in world space.
layout(location = 0) in vec3 a_world;
uniform mat4 u_view_proj;
out vec3 v_world;

void main() {
    v_world = a_world;
    gl_Position = u_view_proj * vec4(a_world, 1.0);
}
