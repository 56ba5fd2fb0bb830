// Single-pass raycaster for NUM_VOLUMES overlapping volumes (DESIGN.md §1 optical model).
//
// Every ray is sampled on the one global grid t = (k + 0.5) * u_step, t measured from the
// eye (perspective) or the eye plane (orthographic). Sample k stands for the step
// [k, k+1) * u_step; each volume's extinction is weighted by the share of that step inside
// its box, so box boundaries need no per-sample test. Extinctions add and emission is
// extinction-weighted: the sample's premultiplied colour is
// (1 - exp(-S d)) / S * sum(sigma_i rgb_i), its alpha 1 - exp(-S d), S = sum sigma_i.
//
// With one volume, the steps that lie wholly inside its box read an opacity-corrected
// table for the scene's step instead (premultiplied (alpha_d rgb, alpha_d), alpha_d =
// 1 - exp(-sigma d)): the same value without the exp and the division per sample.
//
// Clip planes cut each volume's box interval [t_in, t_out] analytically once per ray.
//
// Defines: NUM_VOLUMES (1..29), SHADED_MASK (bit i: volume i is shaded), PERSPECTIVE,
// EARLY_TERMINATION, TF_SIZE, NUM_CLIPS (clip planes of all volumes together, 0..).
#include "common/shading.glsl"

layout(location = 0) out vec4 o_color;

layout(binding = 0) uniform sampler1DArray u_tf;      // layer i: volume i's (rgb, sigma)
layout(binding = 1) uniform sampler1DArray u_tf_step; // layer i: (alpha_d rgb, alpha_d), d = u_step
layout(binding = 2) uniform sampler2DArray u_bounds; // layer i: volume i's (first, -last) occupied t
layout(binding = 3) uniform sampler3D u_volume[NUM_VOLUMES];

uniform vec2 u_image_size;
uniform vec3 u_eye;
uniform vec3 u_right; // scaled by the half-width of the image plane at distance 1 (or
uniform vec3 u_up;    // at the eye plane for orthographic), so ndc maps straight to rays
uniform vec3 u_forward;
uniform float u_step;
uniform bool u_trim_start; // false when the eye is inside the occupied region's bounds

uniform mat4 u_tex_from_world[NUM_VOLUMES];
uniform vec2 u_value_map[NUM_VOLUMES];         // s = clamp(texel * x + y, 0, 1)
uniform mat3 u_normal_from_index[NUM_VOLUMES]; // world gradient from index-space differences
uniform vec3 u_texel[NUM_VOLUMES];             // one voxel in texture coordinates
uniform vec4 u_shading[NUM_VOLUMES];           // ambient, diffuse, specular, shininess

#if NUM_CLIPS > 0
uniform vec4 u_clip[NUM_CLIPS];       // world plane (n, w): kept where dot(n, p) + w >= 0
uniform int u_clip_volume[NUM_CLIPS]; // the volume each one clips
#endif

#include "common/stat_counters.glsl"
const uint kSamples = 0u, kRays = 1u; // the counters

const float kTfScale = float(TF_SIZE - 1) / float(TF_SIZE);
const float kTfOffset = 0.5 / float(TF_SIZE);

// The ray, per volume in texture space, and its parameter interval inside each box.
vec3 g_o[NUM_VOLUMES];
vec3 g_d[NUM_VOLUMES];
float g_t_in[NUM_VOLUMES];
float g_t_out[NUM_VOLUMES];
vec3 g_view_dir;

float classify_s(int i, vec3 p) {
    return clamp(textureLod(u_volume[i], p, 0.0).r * u_value_map[i].x + u_value_map[i].y, 0.0, 1.0);
}

// World gradient of s at texture position p of volume i (shading.hpp's definition).
vec3 gradient(int i, vec3 p) {
    const vec3 e = u_texel[i];
    const vec3 g = vec3(classify_s(i, p + vec3(e.x, 0, 0)) - classify_s(i, p - vec3(e.x, 0, 0)),
                        classify_s(i, p + vec3(0, e.y, 0)) - classify_s(i, p - vec3(0, e.y, 0)),
                        classify_s(i, p + vec3(0, 0, e.z)) - classify_s(i, p - vec3(0, 0, e.z)));
    return u_normal_from_index[i] * (0.5 * g);
}

// The sample at t for the step [t - d/2, t + d/2]: each volume's extinction weighted by the
// share of the step inside its box, extinctions added, emission extinction-weighted.
// Premultiplied rgba.
vec4 sample_mixed(float t) {
    float sum_sigma = 0.0;
    vec3 sum_emission = vec3(0.0);
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        const float w =
            clamp((min(t + 0.5 * u_step, g_t_out[i]) - max(t - 0.5 * u_step, g_t_in[i])) / u_step,
                  0.0, 1.0);
        const vec3 p = g_o[i] + t * g_d[i];
        const float s = classify_s(i, p);
        vec4 tf = textureLod(u_tf, vec2(s * kTfScale + kTfOffset, float(i)), 0.0);
        if (((SHADED_MASK >> i) & 1u) != 0u)
            tf.rgb = shade(u_shading[i], tf.rgb, gradient(i, p), g_view_dir);
        const float sigma = tf.a * w;
        sum_sigma += sigma;
        sum_emission += sigma * tf.rgb;
    }
    const float a = 1.0 - exp(-sum_sigma * u_step);
    const float f = sum_sigma > 1e-6 ? a / sum_sigma : u_step;
    return vec4(sum_emission * f, a);
}

// The sample at texture position p of volume 0 for a step wholly inside its box (one
// volume only). tf_map folds the value window and the TF texel-centre mapping into one
// multiply-add: coordinate = clamp(texel * x + y, kTfOffset, 1 - kTfOffset).
vec4 sample_single(vec3 p, vec2 tf_map) {
    const float u =
        clamp(textureLod(u_volume[0], p, 0.0).r * tf_map.x + tf_map.y, kTfOffset, 1.0 - kTfOffset);
    vec4 c = textureLod(u_tf_step, vec2(u, 0.0), 0.0);
    if ((SHADED_MASK & 1u) != 0u)
        c = shade_premultiplied(u_shading[0], c, gradient(0, p), g_view_dir);
    return c;
}

bool terminated(vec4 acc) {
    return EARLY_TERMINATION != 0 && acc.a >= 0.99;
}

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    const vec2 ndc = gl_FragCoord.xy / u_image_size * 2.0 - 1.0;
#if PERSPECTIVE
    const vec3 origin = u_eye;
    const vec3 dir = normalize(u_forward + ndc.x * u_right + ndc.y * u_up);
#else
    const vec3 origin = u_eye + ndc.x * u_right + ndc.y * u_up;
    const vec3 dir = u_forward;
#endif
    g_view_dir = -dir;

    float t0 = 1e30, t1 = -1e30;
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        g_o[i] = (u_tex_from_world[i] * vec4(origin, 1.0)).xyz;
        g_d[i] = (u_tex_from_world[i] * vec4(dir, 0.0)).xyz;
        const vec3 safe = mix(g_d[i], vec3(1e-20), equal(g_d[i], vec3(0.0)));
        const vec3 inv = 1.0 / safe;
        const vec3 ta = -g_o[i] * inv, tb = (1.0 - g_o[i]) * inv;
        const vec3 tn = min(ta, tb), tf = max(ta, tb);
        g_t_in[i] = max(max(max(tn.x, tn.y), tn.z), 0.0);
        g_t_out[i] = min(min(tf.x, tf.y), tf.z);
    }
#if NUM_CLIPS > 0
    for (int c = 0; c < NUM_CLIPS; ++c) {
        const int i = u_clip_volume[c];
        const float d0 = dot(u_clip[c].xyz, origin) + u_clip[c].w, dd = dot(u_clip[c].xyz, dir);
        if (dd > 0.0)
            g_t_in[i] = max(g_t_in[i], -d0 / dd);
        else if (dd < 0.0)
            g_t_out[i] = min(g_t_out[i], -d0 / dd);
        else if (d0 < 0.0)
            g_t_out[i] = -1e30;
    }
#endif
    for (int i = 0; i < NUM_VOLUMES; ++i)
        if (g_t_out[i] > g_t_in[i]) {
            t0 = min(t0, g_t_in[i]);
            t1 = max(t1, g_t_out[i]);
        }
    // Trim to the occupied bricks; half a step of margin because a step whose centre lies
    // just outside a box still samples the box's (clamped) edge.
    float b_min = 1e30, b_max = -1e30;
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        const vec2 b = texelFetch(u_bounds, ivec3(pixel, i), 0).rg;
        b_min = min(b_min, b.r);
        b_max = max(b_max, -b.g);
    }
    if (u_trim_start)
        t0 = max(t0, b_min - 0.5 * u_step);
    t1 = min(t1, b_max + 0.5 * u_step);

    vec4 acc = vec4(0.0);
    if (t1 > t0) {
        // Sample k sits at (k + 0.5) d and stands for the step [k d, (k + 1) d).
        const int k0 = int(floor(t0 / u_step));
        const int k1 = int(ceil(t1 / u_step));
        int inner0 = k0, inner1 = k0; // [inner0, inner1): steps wholly inside the one box
#if NUM_VOLUMES == 1
        inner0 = clamp(int(ceil(g_t_in[0] / u_step)), k0, k1);
        inner1 = clamp(int(floor(g_t_out[0] / u_step)), inner0, k1);
#endif
        int k = k0;
        for (; k < inner0 && !terminated(acc); ++k)
            acc += (1.0 - acc.a) * sample_mixed((float(k) + 0.5) * u_step);
        const vec2 tf_map = u_value_map[0] * kTfScale + vec2(0.0, kTfOffset);
        vec3 p = g_o[0] + ((float(k) + 0.5) * u_step) * g_d[0];
        const vec3 dp = u_step * g_d[0];
        for (; k < inner1 && !terminated(acc); ++k, p += dp)
            acc += (1.0 - acc.a) * sample_single(p, tf_map);
        for (; k < k1 && !terminated(acc); ++k)
            acc += (1.0 - acc.a) * sample_mixed((float(k) + 0.5) * u_step);
        add_stat(kSamples, uint(k - k0) * uint(NUM_VOLUMES));
        add_stat(kRays, 1u);
    }
    o_color = acc; // the background is composited under at read-back
}
