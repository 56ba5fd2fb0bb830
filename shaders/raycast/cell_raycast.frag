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
// A cell of one volume marches its whole steps by volume_march_steps, as the single-pass
// raycaster does; in a cell of the scene's lone volume with no mesh surface, under ORACLE
// and PREINTEGRATED (common/volumes.glsl) as there: the oracle's longer steps and the
// pre-integrated segments.
//
// Defines: PERSPECTIVE, EARLY_TERMINATION, CAP (the cell reaches the near plane: drawn as
// one full-screen triangle, the entry found from the cell's planes), NUM_MESHES and
// cell_volumes.glsl's (with common/volumes.glsl's ORACLE, PREINTEGRATED, PREINT_SIZE and
// PREINT_LAYERS).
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
// (t_exit, alpha so far, cell id, exit surface)
layout(binding = VF_UNIT_CELL_EXIT) uniform sampler2D u_exit;
// layer v: volume v's (first, -last) occupied t
layout(binding = VF_UNIT_BOUNDS) uniform sampler2DArray u_bounds;
uniform bool u_trim_start; // false when the eye is near the occupied region
uniform float u_cell_id;
uniform float u_step;

#include "common/stat_counters.glsl"

layout(location = 0) out vec4 o_color;

// True when the whole ray (the cells in front, which left `keep` = 1 - alpha, and this
// cell's `acc`) has reached the early-termination threshold.
bool saturated(float keep, vec4 acc) {
    return terminated_at(1.0 - keep * (1.0 - acc.a));
}

#if CELL_VOLUMES > 0
// The share of step k inside [t_in, t_out]: the weight of its extinction.
float weight(int k, float t_in, float t_out) {
    const float a = float(k) * u_step;
    return max(min(a + u_step, t_out) - max(a, t_in), 0.0) / u_step;
}

void advance(vec3 dq[CELL_VOLUMES]) {
    for (int s = 0; s < CELL_VOLUMES; ++s)
        g_q[s] += dq[s];
}
#endif

void main() {
    const vec4 exit = texelFetch(u_exit, ivec2(gl_FragCoord.xy), 0);
    // No discard: a shader that may discard ran the march 2x slower on llvmpipe. Writing
    // zero leaves the pixel as it is under the blending (dst + (1 - dst alpha) * 0).
    o_color = vec4(0.0);
    if (exit.z != u_cell_id)
        return; // the pixel's ray misses this cell
    const float alpha_before = exit.y;
    if (terminated_at(alpha_before))
        return; // saturated by the cells in front: the march is not started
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
    // The march covers the cell trimmed to the occupied bricks of the cell's volumes (half
    // a step of margin: a step whose centre lies just outside a box still samples the
    // box's clamped edge).
    // Steps [k0, inner0) and [inner1, k1) are cut by the cell's boundary; those between
    // lie wholly inside it.
    float first = 1e30, last = -1e30;
    for (int s = 0; s < CELL_VOLUMES; ++s) {
        const vec2 b = texelFetch(u_bounds, ivec3(gl_FragCoord.xy, CELL_VOLUME(s)), 0).rg;
        first = min(first, b.r);
        last = max(last, -b.g);
    }
    const float march_in = u_trim_start ? max(t_in, first - 0.5 * u_step) : t_in;
    const float march_out = min(t_out, last + 0.5 * u_step);
    const int k0 = int(floor(march_in / u_step));
    const int k1 = max(int(ceil(march_out / u_step)), k0);
    const int inner0 = clamp(int(ceil(t_in / u_step)), k0, k1);
    const int inner1 = clamp(int(floor(t_out / u_step)), inner0, k1);
    // The ray in each volume's texture space at sample k0 (g_q), and its step.
    vec3 dq[CELL_VOLUMES];
    cell_positions(origin + ((float(k0) + 0.5) * u_step) * dir);
    for (int s = 0; s < CELL_VOLUMES; ++s)
        dq[s] = volume_dir(CELL_VOLUME(s), u_step * dir);
    int k = k0;
    for (; k < inner0 && !saturated(keep, acc); ++k) {
        acc += (1.0 - acc.a) * cell_mix(weight(k, t_in, t_out), u_step, view_dir);
        advance(dq);
    }
#if CELL_VOLUMES == 1
    // A lone volume's whole steps: the step table (or the oracle's steps, or pre-integrated
    // segments), and per-brick segments when bricked.
    k += volume_march_steps(CELL_VOLUME(0), g_q[0], dq[0], inner1 - k, keep, view_dir, acc);
#else
    for (; k < inner1 && !saturated(keep, acc); ++k) {
        acc += (1.0 - acc.a) * cell_mix(1.0, u_step, view_dir);
        advance(dq);
    }
#endif
    for (; k < k1 && !saturated(keep, acc); ++k) {
        acc += (1.0 - acc.a) * cell_mix(weight(k, t_in, t_out), u_step, view_dir);
        advance(dq);
    }
    add_stat(VF_STAT_SAMPLES, uint(k - k0 - g_steps_skipped) * uint(CELL_VOLUMES));
#endif
    if (!saturated(keep, acc))
        acc += (1.0 - acc.a) * surface_color(exit.w);
    add_stat(VF_STAT_RAYS, 1u); // one segment: the ray in this cell
    o_color = acc;
}
