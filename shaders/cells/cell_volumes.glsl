// Sampling the volumes present in one BSP cell (thesis 002 §3.2.4, instantiated shaders):
// the variant is made by #defines, never by per-volume branches.
//
// Defines: NUM_SCENE_VOLUMES (all the scene's volumes, one sampler each on units
// kFirstVolumeUnit..), CELL_VOLUMES (how many the cell holds, 0..), and for the
// "combination" scheme CELL_VOLUME_LIST (their scene indices, "0, 3, 5") with
// CELL_SHADED_MASK (bit s: the cell's s-th volume is shaded); without CELL_VOLUME_LIST
// (the "count" scheme) the indices come from the uniform u_cell_volume per cell. TF_SIZE.
//
// Optical model (DESIGN.md §1): a segment of length L with every present volume's
// extinction scaled by weight w gives alpha = 1 - exp(-S w L), colour
// sum(sigma_i rgb_i) / S, S = sum sigma_i.
#include "common/shading.glsl"

layout(binding = 0) uniform sampler1DArray u_tf;      // layer i: volume i's (rgb, sigma)
layout(binding = 1) uniform sampler1DArray u_tf_step; // layer i: (alpha_d rgb, alpha_d), d = u_step
layout(binding = 4) uniform sampler3D u_volume[NUM_SCENE_VOLUMES];

uniform mat4 u_tex_from_world[NUM_SCENE_VOLUMES];
uniform vec2 u_value_map[NUM_SCENE_VOLUMES];         // s = clamp(texel * x + y, 0, 1)
uniform mat3 u_normal_from_index[NUM_SCENE_VOLUMES]; // world gradient from index differences
uniform vec3 u_texel[NUM_SCENE_VOLUMES];             // one voxel in texture coordinates
uniform vec4 u_shading[NUM_SCENE_VOLUMES];           // ambient, diffuse, specular, shininess

const float kTfScale = float(TF_SIZE - 1) / float(TF_SIZE);
const float kTfOffset = 0.5 / float(TF_SIZE);

#if CELL_VOLUMES > 0
#ifdef CELL_VOLUME_LIST
const int kCellVolume[CELL_VOLUMES] = int[](CELL_VOLUME_LIST);
#define CELL_VOLUME(s) kCellVolume[s]
#define CELL_SHADED(s) (((CELL_SHADED_MASK >> (s)) & 1) != 0)
#else
uniform int u_cell_volume[CELL_VOLUMES];
uniform int u_cell_shaded_mask;
#define CELL_VOLUME(s) u_cell_volume[s]
#define CELL_SHADED(s) (((u_cell_shaded_mask >> (s)) & 1) != 0)
#endif

float cell_s(int v, vec3 p) {
    return clamp(texture(u_volume[v], p).r * u_value_map[v].x + u_value_map[v].y, 0.0, 1.0);
}

// World gradient of s at texture position p of scene volume v (shading.hpp's definition).
vec3 cell_gradient(int v, vec3 p) {
    const vec3 e = u_texel[v];
    const vec3 g = vec3(cell_s(v, p + vec3(e.x, 0, 0)) - cell_s(v, p - vec3(e.x, 0, 0)),
                        cell_s(v, p + vec3(0, e.y, 0)) - cell_s(v, p - vec3(0, e.y, 0)),
                        cell_s(v, p + vec3(0, 0, e.z)) - cell_s(v, p - vec3(0, 0, e.z)));
    return u_normal_from_index[v] * (0.5 * g);
}

// The premultiplied sample of a segment `len` long with weight `w` at world point `p`.
vec4 cell_sample(vec3 p, float w, float len, vec3 view_dir) {
    float sum_sigma = 0.0;
    vec3 sum_emission = vec3(0.0);
    for (int s = 0; s < CELL_VOLUMES; ++s) {
        const int v = CELL_VOLUME(s);
        const vec3 q = (u_tex_from_world[v] * vec4(p, 1.0)).xyz;
        vec4 tf = texture(u_tf, vec2(cell_s(v, q) * kTfScale + kTfOffset, float(v)));
        if (CELL_SHADED(s))
            tf.rgb = shade(u_shading[v], tf.rgb, cell_gradient(v, q), view_dir);
        sum_sigma += tf.a;
        sum_emission += tf.a * tf.rgb;
    }
    const float a = 1.0 - exp(-sum_sigma * w * len);
    const float f = sum_sigma > 1e-6 ? a / sum_sigma : w * len;
    return vec4(sum_emission * f, a);
}

// The premultiplied sample of one whole step of the scene's step length (the
// opacity-corrected table when the cell holds a single volume).
vec4 cell_sample_step(vec3 p, float step_len, vec3 view_dir) {
#if CELL_VOLUMES == 1
    const int v = CELL_VOLUME(0);
    const vec3 q = (u_tex_from_world[v] * vec4(p, 1.0)).xyz;
    const float u = clamp(texture(u_volume[v], q).r * (u_value_map[v].x * kTfScale) +
                              (u_value_map[v].y * kTfScale + kTfOffset),
                          kTfOffset, 1.0 - kTfOffset);
    vec4 c = texture(u_tf_step, vec2(u, float(v)));
    if (CELL_SHADED(0))
        c = shade_premultiplied(u_shading[v], c, cell_gradient(v, q), view_dir);
    return c;
#else
    return cell_sample(p, 1.0, step_len, view_dir);
#endif
}
#endif
