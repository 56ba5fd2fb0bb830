// Sampling the volumes present in one BSP cell (thesis 002 §3.2.4, instantiated shaders):
// the variant is made by #defines, never by per-volume branches.
//
// The cell's volumes sit in slots 0..CELL_VOLUMES-1; slot s is scene volume CELL_VOLUME(s),
// sampled through common/volumes.glsl (its parameters, atlas and TF layer are that
// volume's). For the per-combination scheme CELL_VOLUME_LIST ("0, 3") makes the slots
// constants of the variant, one variant per exact volume set (a TF layer read from a
// uniform made llvmpipe's march 1.25x slower); without it (the per-count scheme, one
// variant per count) the slots are the uniform u_cell_volume, set per cell.
//
// Optical model (DESIGN.md §1): a segment of length L with every present volume's
// extinction scaled by weight w gives alpha = 1 - exp(-S w L), colour
// sum(sigma_i rgb_i) / S, S = sum sigma_i.
//
// Defines: CELL_VOLUMES (how many volumes the cell holds, 0..), CELL_VOLUME_LIST, and
// common/volumes.glsl's.
#include "common/volumes.glsl"

#if CELL_VOLUMES > 0
#ifdef CELL_VOLUME_LIST
const int kCellVolume[CELL_VOLUMES] = int[](CELL_VOLUME_LIST);
#define CELL_VOLUME(s) kCellVolume[s]
#else
uniform int u_cell_volume[CELL_VOLUMES];
#define CELL_VOLUME(s) u_cell_volume[s]
#endif

// The volume coordinates of the current sample in the cell's volumes (a global, not an
// array parameter: copying arrays in and out made llvmpipe's march 1.2x slower).
vec3 g_q[CELL_VOLUMES];

// The premultiplied sample of a segment `len` long with every volume's extinction weighted
// by `w`, at the positions g_q.
vec4 cell_mix(float w, float len, vec3 view_dir) {
    float sum_sigma = 0.0;
    vec3 sum_emission = vec3(0.0);
    for (int s = 0; s < CELL_VOLUMES; ++s) {
        const vec4 tf = volume_classify(CELL_VOLUME(s), g_q[s], view_dir);
        sum_sigma += tf.a;
        sum_emission += tf.a * tf.rgb;
    }
    const float a = 1.0 - exp(-sum_sigma * w * len);
    const float f = sum_sigma > 1e-6 ? a / sum_sigma : w * len;
    return vec4(sum_emission * f, a);
}

// Sets g_q to world point p.
void cell_positions(vec3 p) {
    for (int s = 0; s < CELL_VOLUMES; ++s)
        g_q[s] = volume_coord(CELL_VOLUME(s), p);
}

// The sample of a segment at world point p.
vec4 cell_sample(vec3 p, float w, float len, vec3 view_dir) {
    cell_positions(p);
    return cell_mix(w, len, view_dir);
}
#endif
