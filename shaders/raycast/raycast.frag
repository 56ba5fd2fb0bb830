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
// 1 - exp(-sigma d)): the same value without the exp and the division per sample; and a
// bricked volume is marched there by per-brick segments (volume_march_steps).
//
// Clip planes cut each volume's box interval [t_in, t_out] analytically once per ray.
// Volumes are sampled through common/volumes.glsl (bricks in atlases, any number).
//
// Defines: common/volumes.glsl's, PERSPECTIVE, EARLY_TERMINATION, NUM_CLIPS (clip planes
// of all volumes together, 0..).
#include "common/pixel_ray.glsl"
#include "common/volumes.glsl"
#include "common/clip_planes.glsl"

layout(location = 0) out vec4 o_color;
// The renderer draws this pass under the ray bounds' coverage stencil (a pixel whose ray meets
// no occupied brick is not shaded at all); the early test is what lets llvmpipe skip those
// pixels, as the frame counters' atomics would otherwise keep the test after the shader.
layout(early_fragment_tests) in;

// layer i: volume i's (first, -last) occupied t
layout(binding = VF_UNIT_BOUNDS) uniform sampler2DArray u_bounds;

uniform float u_step;
uniform bool u_trim_start; // false when the eye is inside the occupied region's bounds

#include "common/stat_counters.glsl"

// The ray, per volume in volume coordinates, and its parameter interval inside each box.
vec3 g_o[NUM_VOLUMES];
vec3 g_d[NUM_VOLUMES];
float g_t_in[NUM_VOLUMES];
float g_t_out[NUM_VOLUMES];
vec3 g_view_dir;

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
        const vec4 tf = volume_classify(i, g_o[i] + t * g_d[i], g_view_dir);
        const float sigma = tf.a * w;
        sum_sigma += sigma;
        sum_emission += sigma * tf.rgb;
    }
    const float a = 1.0 - exp(-sum_sigma * u_step);
    const float f = sum_sigma > 1e-6 ? a / sum_sigma : u_step;
    return vec4(sum_emission * f, a);
}

void main() {
    const ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec3 origin, dir;
    pixel_ray(origin, dir);
    g_view_dir = -dir;

    float t0 = 1e30, t1 = -1e30;
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        g_o[i] = volume_coord(i, origin);
        g_d[i] = volume_dir(i, dir);
        const vec2 t = clip_ray_interval(i, volume_ray_interval(i, g_o[i], g_d[i]), origin, dir);
        g_t_in[i] = t.x;
        g_t_out[i] = t.y;
    }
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
        for (; k < inner0 && !terminated_at(acc.a); ++k)
            acc += (1.0 - acc.a) * sample_mixed((float(k) + 0.5) * u_step);
#if NUM_VOLUMES == 1
        vec3 p = g_o[0] + ((float(k) + 0.5) * u_step) * g_d[0];
        k += volume_march_steps(0, p, u_step * g_d[0], inner1 - k, 1.0, g_view_dir, acc);
#endif
        for (; k < k1 && !terminated_at(acc.a); ++k)
            acc += (1.0 - acc.a) * sample_mixed((float(k) + 0.5) * u_step);
        add_stat(VF_STAT_SAMPLES, uint(k - k0 - g_steps_skipped) * uint(NUM_VOLUMES));
        add_stat(VF_STAT_RAYS, 1u);
    }
    o_color = acc; // the background is composited under at read-back
}
