// Sampling the volumes present in one BSP cell (thesis 002 §3.2.4, instantiated shaders):
// the variant is made by #defines, never by per-volume branches.
//
// The cell's volumes sit in slots 0..CELL_VOLUMES-1: slot s's texture is bound to unit
// 5 + s and its parameters are the slot arrays below, so every sampler index is the
// unrolled loop counter (llvmpipe, like most drivers, is many times slower with sampler
// indices it cannot resolve at compile time). The renderer binds and sets the slots per
// cell.
//
// Defines: CELL_VOLUMES (how many volumes the cell holds, 0..), TF_SIZE, and for the
// per-combination scheme CELL_SHADED_MASK (bit s: slot s is shaded) and CELL_TF_LAYERS
// (the slots' scene volume indices, "0.0, 3.0"): the variant is made per exact volume set,
// whose slot uniforms are set once per frame. Without them (the per-count scheme, one
// variant per count) mask and layers are the uniforms u_cell_shaded_mask and u_tf_layer,
// and the slot uniforms change from cell to cell.
//
// Every fetch is textureLod(.., 0): the textures have one level, and llvmpipe computes
// implicit derivatives in these loops at a cost (texture() made the march 1.9x slower).
//
// Optical model (DESIGN.md §1): a segment of length L with every present volume's
// extinction scaled by weight w gives alpha = 1 - exp(-S w L), colour
// sum(sigma_i rgb_i) / S, S = sum sigma_i.
#include "common/shading.glsl"

layout(binding = 0) uniform sampler1DArray u_tf;      // layer i: volume i's (rgb, sigma)
layout(binding = 1) uniform sampler1DArray u_tf_step; // layer i: (alpha_d rgb, alpha_d), d = u_step

const float kTfScale = float(TF_SIZE - 1) / float(TF_SIZE);
const float kTfOffset = 0.5 / float(TF_SIZE);

#if CELL_VOLUMES > 0
layout(binding = 5) uniform sampler3D u_volume[CELL_VOLUMES];
uniform mat4 u_tex_from_world[CELL_VOLUMES];
uniform vec2 u_value_map[CELL_VOLUMES];         // s = clamp(texel * x + y, 0, 1)
uniform mat3 u_normal_from_index[CELL_VOLUMES]; // world gradient from index differences
uniform vec3 u_texel[CELL_VOLUMES];             // one voxel in texture coordinates
uniform vec4 u_shading[CELL_VOLUMES];           // ambient, diffuse, specular, shininess
#ifdef CELL_SHADED_MASK
// The volumes' scene indices (their TF layers) and shading are constants of the variant: a
// layer read from a uniform made llvmpipe's march 1.25x slower.
const float kTfLayer[CELL_VOLUMES] = float[](CELL_TF_LAYERS);
#define CELL_TF_LAYER(s) kTfLayer[s]
#define CELL_SHADED(s) (((CELL_SHADED_MASK >> (s)) & 1) != 0)
#else
uniform float u_tf_layer[CELL_VOLUMES]; // the volumes' scene indices: their TF layers
#define CELL_TF_LAYER(s) u_tf_layer[s]
uniform int u_cell_shaded_mask;
#define CELL_SHADED(s) (((u_cell_shaded_mask >> (s)) & 1) != 0)
#endif

// s of slot v at texture position p.
float cell_s(int v, vec3 p) {
    return clamp(textureLod(u_volume[v], p, 0.0).r * u_value_map[v].x + u_value_map[v].y, 0.0, 1.0);
}

// World gradient of s at texture position p of slot v (shading.hpp's definition).
vec3 cell_gradient(int v, vec3 p) {
    const vec3 e = u_texel[v];
    const vec3 g = vec3(cell_s(v, p + vec3(e.x, 0, 0)) - cell_s(v, p - vec3(e.x, 0, 0)),
                        cell_s(v, p + vec3(0, e.y, 0)) - cell_s(v, p - vec3(0, e.y, 0)),
                        cell_s(v, p + vec3(0, 0, e.z)) - cell_s(v, p - vec3(0, 0, e.z)));
    return u_normal_from_index[v] * (0.5 * g);
}

// The texture positions of the current sample in the cell's volumes (a global, not an
// array parameter: copying arrays in and out made llvmpipe's march 1.2x slower).
vec3 g_q[CELL_VOLUMES];

// The premultiplied sample of a segment `len` long with every volume's extinction weighted
// by `w`, at the positions g_q.
vec4 cell_mix(float w, float len, vec3 view_dir) {
    float sum_sigma = 0.0;
    vec3 sum_emission = vec3(0.0);
    for (int s = 0; s < CELL_VOLUMES; ++s) {
        vec4 tf = textureLod(u_tf, vec2(cell_s(s, g_q[s]) * kTfScale + kTfOffset, CELL_TF_LAYER(s)),
                             0.0);
        if (CELL_SHADED(s))
            tf.rgb = shade(u_shading[s], tf.rgb, cell_gradient(s, g_q[s]), view_dir);
        sum_sigma += tf.a;
        sum_emission += tf.a * tf.rgb;
    }
    const float a = 1.0 - exp(-sum_sigma * w * len);
    const float f = sum_sigma > 1e-6 ? a / sum_sigma : w * len;
    return vec4(sum_emission * f, a);
}

// The sample of one whole step of the scene's step length at g_q: with a single volume the
// opacity-corrected table (no exp or division), else cell_mix with w = 1.
vec4 cell_step(float step_len, vec3 view_dir) {
#if CELL_VOLUMES == 1
    const float u = clamp(textureLod(u_volume[0], g_q[0], 0.0).r * (u_value_map[0].x * kTfScale) +
                              (u_value_map[0].y * kTfScale + kTfOffset),
                          kTfOffset, 1.0 - kTfOffset);
    vec4 c = textureLod(u_tf_step, vec2(u, CELL_TF_LAYER(0)), 0.0);
    if (CELL_SHADED(0))
        c = shade_premultiplied(u_shading[0], c, cell_gradient(0, g_q[0]), view_dir);
    return c;
#else
    return cell_mix(1.0, step_len, view_dir);
#endif
}

// Sets g_q to world point p.
void cell_positions(vec3 p) {
    for (int s = 0; s < CELL_VOLUMES; ++s)
        g_q[s] = (u_tex_from_world[s] * vec4(p, 1.0)).xyz;
}

// The same at a world point: the sample of a segment and of a whole step.
vec4 cell_sample(vec3 p, float w, float len, vec3 view_dir) {
    cell_positions(p);
    return cell_mix(w, len, view_dir);
}

vec4 cell_sample_step(vec3 p, float step_len, vec3 view_dir) {
    cell_positions(p);
    return cell_step(step_len, view_dir);
}
#endif
