// March pass of the cell raycaster (thesis 002 Algorithm 5, steps 7-11): the front faces
// of one cell integrate that cell's volumes from the entry to the exit written by the exit
// pass, and the result is blended under what lies in front (front-to-back, premultiplied:
// src factor 1 - dst alpha, dst factor 1).
//
// All cells share one global sampling grid: sample k sits at t = (k + 0.5) d, t from the
// eye (or the eye plane), and stands for the step [k d, (k + 1) d). A step cut by the cell
// boundary is taken with its extinction weighted by the share inside the cell, so the two
// cells sharing it add up to the unsplit step (exactly, when they hold the same volumes).
// A mesh face the ray enters or leaves through adds its surface colour there.
//
// Defines: PERSPECTIVE, EARLY_TERMINATION, CAP (the cell reaches the near plane: drawn as
// one full-screen triangle, the entry found from the cell's planes), NUM_MESHES and
// cell_volumes.glsl's.
#include "cells/cell_volumes.glsl"
#include "cells/mesh_surface.glsl"
#include "common/pixel_ray.glsl"

#if !CAP
flat in vec4 v_plane;
flat in int v_mesh;
#else
uniform int u_cap_planes;
uniform vec4 u_cap_plane[64]; // the cell's outward planes
#endif
layout(binding = 3) uniform sampler2D u_exit; // (t_exit, alpha so far, cell id, exit surface)
uniform float u_cell_id;
uniform float u_step;

layout(std430, binding = 0) buffer Stats {
    uint samples;
    uint segments;
};

layout(location = 0) out vec4 o_color;

// True when the whole ray (the cells in front, which left `keep` = 1 - alpha, and this
// cell's `acc`) has reached the early-termination threshold.
bool saturated(float keep, vec4 acc) {
    return EARLY_TERMINATION != 0 && 1.0 - keep * (1.0 - acc.a) >= 0.99;
}

#if CELL_VOLUMES > 0
// Step k cut to [t_in, t_out]: sampled at the step's centre, extinction weighted by the
// share of the step inside the cell.
vec4 partial_step(int k, float t_in, float t_out, vec3 origin, vec3 dir) {
    const float a = float(k) * u_step, b = a + u_step;
    const float w = max(min(b, t_out) - max(a, t_in), 0.0) / u_step;
    return cell_sample(origin + (a + 0.5 * u_step) * dir, w, u_step, -dir);
}
#endif

void main() {
    const vec4 exit = texelFetch(u_exit, ivec2(gl_FragCoord.xy), 0);
    if (exit.z != u_cell_id)
        discard; // the pixel's ray misses this cell
    const float alpha_before = exit.y;
    if (EARLY_TERMINATION != 0 && alpha_before >= 0.99)
        discard; // saturated by the cells in front: the march is not started
    vec3 origin, dir;
    pixel_ray(origin, dir);
    const vec3 view_dir = -dir;
#if CAP
    float t_in = 0.0;
    for (int i = 0; i < u_cap_planes; ++i)
        if (dot(u_cap_plane[i].xyz, dir) < 0.0)
            t_in = max(t_in, plane_t(u_cap_plane[i], origin, dir));
    const float entry_surface = -1.0;
#else
    const float t_in = max(plane_t(v_plane, origin, dir), 0.0);
    const float entry_surface = encode_surface(v_mesh, v_plane.xyz, view_dir);
#endif
    const float t_out = exit.x;

    const float keep = 1.0 - alpha_before;
    vec4 acc = surface_color(entry_surface);
#if CELL_VOLUMES > 0
    // Steps [k0, inner0) and [inner1, k1) are cut by the cell's boundary; those between
    // lie wholly inside it.
    const int k0 = int(floor(t_in / u_step));
    const int k1 = max(int(ceil(t_out / u_step)), k0);
    const int inner0 = clamp(int(ceil(t_in / u_step)), k0, k1);
    const int inner1 = clamp(int(floor(t_out / u_step)), inner0, k1);
    int k = k0;
    for (; k < inner0 && !saturated(keep, acc); ++k)
        acc += (1.0 - acc.a) * partial_step(k, t_in, t_out, origin, dir);
    for (; k < inner1 && !saturated(keep, acc); ++k)
        acc += (1.0 - acc.a) *
               cell_sample_step(origin + ((float(k) + 0.5) * u_step) * dir, u_step, view_dir);
    for (; k < k1 && !saturated(keep, acc); ++k)
        acc += (1.0 - acc.a) * partial_step(k, t_in, t_out, origin, dir);
    atomicAdd(samples, uint(k - k0) * uint(CELL_VOLUMES));
#endif
    if (!saturated(keep, acc))
        acc += (1.0 - acc.a) * surface_color(exit.w);
    atomicAdd(segments, 1u);
    o_color = acc;
}
