// Exit pass of the cell raycaster (thesis 002 Algorithm 5, steps 2-6): the back faces of
// one cell write, per pixel, where the ray leaves the cell, the opacity accumulated in
// front of it so far (thesis footnote 4), the cell's id and the mesh surface it leaves
// through. The t comes from the face's plane, not the interpolated position, so two cells
// sharing a face compute bitwise the same t and meet without a seam.
// Defines: PERSPECTIVE, NUM_MESHES.
#include "common/bindings.h"
#include "common/shading.glsl"
#include "cells/mesh_surface.glsl"
#include "common/pixel_ray.glsl"

flat in vec4 v_plane;
flat in int v_mesh;
layout(binding = VF_UNIT_ACCUMULATED) uniform sampler2D u_accumulated; // the colour so far
uniform float u_cell_id;
layout(location = 0) out vec4 o_exit; // (t_exit, alpha so far, cell id, exit surface)

void main() {
    vec3 origin, dir;
    pixel_ray(origin, dir);
    const float alpha = texelFetch(u_accumulated, ivec2(gl_FragCoord.xy), 0).a;
    o_exit = vec4(plane_t(v_plane, origin, dir), alpha, u_cell_id,
                  encode_surface(v_mesh, v_plane.xyz, -dir));
}
