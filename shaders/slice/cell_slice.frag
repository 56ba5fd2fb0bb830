// One slab of one BSP cell in the cell slicer (thesis 002 Algorithm 4), blended under what
// lies in front (front to back, premultiplied: src factor 1 - dst alpha, dst factor 1).
//
// The polygon lies on the slab's centre plane z = (k + 0.5) d (z: depth along u_forward) and
// covers the rays that cross the cell within the slab [k d, (k + 1) d). A ray crosses the
// whole slab over the length d / cos(ray, forward) (perspective; d orthographic); the
// sample at the centre plane stands for the part of that length inside the cell, found
// from the cell's planes, so the cells sharing a slab add up to the unsplit slab (as the
// cell raycaster's cut steps do) and the sum converges to the reference's integral.
//
// With PREINTEGRATED 1 (a scene's lone volume under transfer_function.preintegrated) the
// slab is instead the pre-integrated segment between the values where the ray crosses its
// front face k d and its back face (k + 1) d (two fetches: a fragment has no neighbour in
// front to carry a value from), lit with the gradient at the centre plane. These are the
// raycaster's pre-integrated steps (orthographic, slab k is its step k): segments between
// the slab centres, one slab apart, would leave a ray's last half slab in a cell out. The
// one table is of the scene step d; the ray's length in the cell, d / cos(ray, forward) or
// less, is taken by lengthen_step, which keeps the optical depth exact (it is linear in the
// length for given end values) and gives a cut slab's two cells the whole slab's segment
// between them, as the point samples' weights do.
//
// Defines: PERSPECTIVE, MAX_CELL_PLANES, cell_volumes.glsl's (CELL_VOLUMES >= 1) and
// common/volumes.glsl's PREINTEGRATED, PREINT_SIZE, PREINT_LAYERS (1).
#include "cells/cell_volumes.glsl"
#include "common/pixel_ray.glsl"

// The stencil test of early termination runs before the shader, so saturated pixels are
// neither sampled nor counted.
layout(early_fragment_tests) in;

flat in vec4 v_data;
uniform int u_cell_planes;
uniform vec4 u_cell_plane[MAX_CELL_PLANES]; // outward (n, w): dot(n, p) + w <= 0 inside
uniform float u_step;                       // slab thickness d, world units

#include "common/stat_counters.glsl"

layout(location = 0) out vec4 o_color;

void main() {
    vec3 origin, dir;
    pixel_ray(origin, dir);
#if PERSPECTIVE
    const float ray_step = u_step / dot(dir, u_forward); // ray length per slab
#else
    const float ray_step = u_step;
#endif
    const float k = v_data.x;
    const float t0 = k * ray_step, t1 = t0 + ray_step;
    float t_in = 0.0, t_out = 3.0e38;
    for (int i = 0; i < u_cell_planes; ++i) {
        const float facing = dot(u_cell_plane[i].xyz, dir);
        const float t = plane_t(u_cell_plane[i], origin, dir);
        if (facing < 0.0)
            t_in = max(t_in, t);
        else if (facing > 0.0)
            t_out = min(t_out, t);
    }
    const float len = min(t1, t_out) - max(t0, t_in);
    // No discard (it made llvmpipe's cell raycaster 2x slower): zero leaves the pixel as
    // it is under the front-to-back blending.
    o_color = vec4(0.0);
    if (len <= 0.0)
        return; // the ray misses the cell within this slab
#if PREINTEGRATED && CELL_VOLUMES == 1
    const int v = CELL_VOLUME(0);
    const vec3 front = volume_coord(v, origin + t0 * dir);
    const vec3 back = volume_coord(v, origin + t1 * dir);
    o_color = lengthen_step(preintegrated_shaded(v, volume_s(v, front), volume_s(v, back), 0.0,
                                                 0.5 * (front + back), -dir),
                            len / u_step);
    add_stat(VF_STAT_SAMPLES, 2u);
#else
    o_color = cell_sample(origin + ((k + 0.5) * ray_step) * dir, 1.0, len, -dir);
    add_stat(VF_STAT_SAMPLES, uint(CELL_VOLUMES));
#endif
}
