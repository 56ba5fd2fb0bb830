// Adaptive sampling in three dimensions (seed 000, Kraus et al., §3; Figures 4, 7 and 8) of
// a lone volume: view-aligned slices one base step apart, sampling points skipped along the
// view rays by the slice-index rule and across each slice by an image pyramid of LMAX + 1
// levels whose finer pixels are synthesised from coarser ones where the oracle allows, and
// pre-integrated segments composited on level 0. The rules are sampling/adaptive_slices.hpp's.
//
// On GL 4.5: one workgroup per TILE x TILE tile of the image walks all the slices that meet
// the tile's rays, front to back. Level 0 lives in the registers of the invocation owning
// each pixel; levels 1..LMAX live in shared memory with an apron of one pixel on every side,
// which the synthesis of the level below reads. The apron's pixels are computed by the rule
// like any other (so twice, by both tiles beside it); a tile's first slice is a multiple of
// 2^LMAX, where every pixel of every level is sampled or synthesised afresh, so a tile
// starting there computes what a walk from slice 0 would. One barrier before a slice's
// pyramid levels and one after each.
//
// Where this differs from the paper, and why:
// - Figure 4 tests d_l < 2^(l_slice + 1) after the synthesis has overwritten d_l; §3.3 says
//   the test is the skipping condition of §3.1, which reads the distance stored before the
//   slice. Testing the new value would drop the segment of a pixel whose synthesised
//   distance grew, so both the synthesis and the compositing test the stored distance.
// - The paper assumes the slice distance equals the distance between neighbouring rays. Here
//   the base step is render.step and a pixel's width on the slice is u_lateral base steps
//   (times the depth in perspective), so a level-l pixel is synthesised where the oracle's
//   distance is at least 2^(l+1) pixel widths, the spacing of the coarser pixels it comes from.
// - The volume ends at its box (DESIGN.md §1): a segment is composited for the length of ray
//   inside the box and the clip planes, which in perspective is 1 / cos of the ray's angle
//   longer than the slices' distance, from the tables of whole base steps interpolated
//   linearly between lengths (exact on whole steps; orthographic segments inside the box
//   are whole). Samples outside the box read the clamped edge.
// - Early ray termination (the paper's future work): a pixel stops at TERMINATION_ALPHA,
//   a tile when all its pixels have stopped or left the volume.
//
// Counters: fragments (pixel-level work items: a pixel of a level taking part in a slice),
// samples (volume fetches), syntheses.
//
// Defines: TILE, LMAX (0: every pixel samples every slice, plain pre-integrated slicing),
// LEVEL_SIDES and LEVEL_OFFSETS (per level 0..LMAX: its side with the apron and its first
// entry in s_pyramid; level 0's unused), PYRAMID_PIXELS, PERSPECTIVE, NUM_CLIPS, ORACLE,
// PREINTEGRATED 1, COMPUTE_STAGE 1 and common/volumes.glsl's.
#include "common/pixel_ray.glsl"
#include "common/volumes.glsl"
#include "common/clip_planes.glsl"
#include "common/stat_counters.glsl"

layout(local_size_x = TILE, local_size_y = TILE) in;
layout(rgba32f, binding = VF_IMAGE_OUTPUT) uniform writeonly image2D u_color;

uniform float u_step;     // the base step: the distance between slices, world units
uniform float u_depth0;   // the view depth of slice 0 (from the eye, or the eye plane)
uniform int u_last_slice; // a multiple of 2^LMAX
uniform float u_lateral;  // a level-0 pixel's width in base steps (perspective: at depth 1)
uniform int u_tile_row0;  // the first row of tiles of this dispatch (a band of the frame)

const int kNever = 0x7fffffff; // no next slice

#if LMAX > 0
const int kSide[LMAX + 1] = int[](LEVEL_SIDES);
const int kOffset[LMAX + 1] = int[](LEVEL_OFFSETS);
shared vec2 s_pyramid[PYRAMID_PIXELS]; // (s, d) of the pixels of levels 1..LMAX
#endif
shared uint s_first, s_last; // the slices the tile's rays meet
shared uint s_next[3];       // the next slice a pixel of the tile takes part in, by visit in turn
shared uint s_busy[3];       // whether a pixel of the tile still composites, by visit in turn

// §3.1: a pixel storing distance d takes part in slice work of level l_slice.
bool takes_part(float d, int l_slice) {
    return l_slice == LMAX || d < exp2(float(l_slice + 1));
}

// The level of a stored distance d >= 1: the pixel takes part in slices whose index is a
// multiple of 2^distance_level(d) (§3.1; sampling/adaptive_slices.hpp's next_slice_distance).
int distance_level(float d) {
    return min(findMSB(uint(max(d, 1.0))), LMAX);
}

// The first slice after slice i whose index is a multiple of 2^level.
int next_slice(int i, int level) {
    return ((i >> level) + 1) << level;
}

// A level-0 pixel's width on the slice at view depth z, in base steps.
float lateral(float z) {
#if PERSPECTIVE
    return u_lateral * z;
#else
    return u_lateral;
#endif
}

// The ray through window position w in volume coordinates: the point at view depth z is
// o + z dz.
void volume_ray(vec2 w, out vec3 o, out vec3 dz, out vec3 origin, out vec3 dir) {
    pixel_ray_at(w, origin, dir);
    o = volume_coord(0, origin);
    dz = volume_dir(0, dir) / dot(dir, u_forward);
}

// SAMPLEDATA and SAMPLEORACLE (Figure 7) at volume coordinates c: (s, d).
vec2 sample_at(vec3 c) {
#if ORACLE
    return vec2(volume_s(0, c), float(oracle_steps(c)));
#else
    return vec2(volume_s(0, c), 1.0);
#endif
}

#if LMAX > 0
int pyramid_index(int l, ivec2 p) {
    return kOffset[l] + (p.y + 1) * kSide[l] + (p.x + 1);
}

// SYNTHESIZEDATA and SYNTHESIZEORACLE (Figures 5-7): pixel p of level l from the four
// nearest pixels of level l + 1 with the biquadratic B-spline weights 9/16, 3/16, 3/16, 1/16.
vec2 synthesize(int l, ivec2 p) {
    const ivec2 c = p >> 1; // arithmetic: the apron's -1 lies in coarse pixel -1
    const ivec2 n = c + mix(ivec2(-1), ivec2(1), equal(p & 1, ivec2(1)));
    return (9.0 * s_pyramid[pyramid_index(l + 1, c)] +
            3.0 * s_pyramid[pyramid_index(l + 1, ivec2(n.x, c.y))] +
            3.0 * s_pyramid[pyramid_index(l + 1, ivec2(c.x, n.y))] +
            s_pyramid[pyramid_index(l + 1, n)]) *
           (1.0 / 16.0);
}
#endif

void main() {
    const ivec2 tile = (ivec2(gl_WorkGroupID.xy) + ivec2(0, u_tile_row0)) * TILE;
    const ivec2 local = ivec2(gl_LocalInvocationID.xy);
    const ivec2 pixel = tile + local;
    const uint me = gl_LocalInvocationIndex;
    if (me == 0u) {
        s_first = 0xffffffffu;
        s_last = 0u;
        s_next[0] = s_next[1] = s_next[2] = uint(kNever);
        s_busy[0] = s_busy[1] = s_busy[2] = 0u;
    }
    barrier();

    // This pixel's ray and the depths [z_in, z_out] where it lies in the box and the clips.
    vec3 o, dz, origin, dir;
    volume_ray(vec2(pixel) + 0.5, o, dz, origin, dir);
    const float cos_angle = dot(dir, u_forward);
    const vec2 t = clip_ray_interval(
        0, volume_ray_interval(0, volume_coord(0, origin), volume_dir(0, dir)), origin, dir);
    const float z_in = t.x * cos_angle, z_out = t.y * cos_angle;
    bool live = all(lessThan(pixel, ivec2(u_image_size))) && z_out > z_in;
    if (live) {
        atomicMin(s_first, uint(max(floor((z_in - u_depth0) / u_step), 0.0)));
        atomicMax(s_last, uint(ceil((z_out - u_depth0) / u_step)));
    }
    barrier();

    vec4 acc = vec4(0.0);
    uint fragments = 0u, samples = 0u, syntheses = 0u;
    if (s_first <= s_last) { // uniform: every invocation reads the same after the barrier
        const int period = 1 << LMAX;
        const int first = int(s_first) / period * period;
        const int last = min((int(s_last) + period - 1) / period * period, u_last_slice);
        float s0 = 0.0, d0 = 1.0, s_prev = 0.0; // level 0: this pixel's value and distance
        int i_prev = -1;                        // the slice of s_prev
        int next0 = first;                      // the next slice this pixel takes part in
#if LMAX > 0
        int next_coarse[LMAX + 1]; // per level, of this invocation's pixel there (q = me)
        for (int l = 0; l <= LMAX; ++l)
            next_coarse[l] = first;
#endif
        int check = 0; // the tile's visits to s_next and s_busy
        for (int i = first, visit = 0; i <= last; ++visit) {
            const int l_slice = i == 0 ? LMAX : min(findLSB(i), LMAX);
            const float z = u_depth0 + float(i) * u_step;
#if LMAX > 0
            if (l_slice > 0) {
                barrier(); // the previous slice's reads of the pyramid are done
                for (int l = l_slice; l >= 1; --l) {
                    const int side = kSide[l];
                    const int q = int(me); // side^2 <= TILE^2: one pixel an invocation
                    if (q < side * side) {
                        const ivec2 p = ivec2(q % side, q / side) - 1;
                        const int at = kOffset[l] + q;
                        vec2 v = s_pyramid[at];
                        if (takes_part(v.y, l_slice)) { // else it keeps its stored values
                            ++fragments;
                            bool fetch = true; // on level l_slice: nothing to synthesise from
                            if (l < l_slice) {
                                v = synthesize(l, p);
                                ++syntheses;
                                fetch = v.y < exp2(float(l + 1)) * lateral(z);
                            }
                            if (fetch) {
                                vec3 po, pdz, porigin, pdir;
                                volume_ray(vec2(tile) + exp2(float(l)) * (vec2(p) + 0.5), po, pdz,
                                           porigin, pdir);
                                v = sample_at(po + z * pdz);
                                ++samples;
                            }
                            s_pyramid[at] = v;
                            next_coarse[l] = next_slice(i, max(l, distance_level(v.y)));
                        }
                    }
                    barrier();
                }
            }
#endif
            if (live && takes_part(d0, l_slice)) {
                ++fragments;
                bool fetch = true;
#if LMAX > 0
                if (l_slice > 0) {
                    const vec2 v = synthesize(0, local);
                    s0 = v.x;
                    d0 = v.y;
                    ++syntheses;
                    fetch = d0 < 2.0 * lateral(z);
                }
#endif
                const vec3 c = o + z * dz;
                if (fetch) {
                    const vec2 v = sample_at(c);
                    s0 = v.x;
                    d0 = v.y;
                    ++samples;
                }
                if (i_prev >= 0) { // ACCUMULATECOLOR (Figure 8) of the segment [i_prev, i]
                    const float a = u_depth0 + float(i_prev) * u_step;
                    const float inside = min(z, z_out) - max(a, z_in);
                    if (inside > 0.0) {
                        // The ray's length inside, in base steps: table layers are 1 apart.
                        vec4 segment = preintegrated_segment(
                            s_prev, s0, min(inside / (u_step * cos_angle), float(PREINT_LAYERS - 1)));
                        if (kVolumeShaded[0])
                            segment = shade_premultiplied(u_volumes[0].shading, segment,
                                                          volume_gradient(0, c), -dir);
                        acc += (1.0 - acc.a) * segment;
                    }
                }
                s_prev = s0;
                i_prev = i;
                next0 = next_slice(i, distance_level(d0));
                live = !terminated_at(acc.a) && z < z_out;
            }
#if LMAX == 0
            // Every pixel takes part in every slice: the tile checks every 8 slices whether
            // one of them still composites.
            ++i;
            if ((visit & 7) != 7)
                continue;
            const int next = i;
#else
            // The tile goes on to the next slice any of its pixels takes part in, while one of
            // its own pixels still composites.
            int next = live ? next0 : kNever;
            for (int l = 1; l <= LMAX; ++l)
                if (int(me) < kSide[l] * kSide[l])
                    next = min(next, next_coarse[l]);
#endif
            if (me == 0u) {
                s_next[(check + 1) % 3] = uint(kNever); // last read two checks ago
                s_busy[(check + 1) % 3] = 0u;
            }
            atomicMin(s_next[check % 3], uint(next));
            if (live)
                s_busy[check % 3] = 1u;
            barrier();
            if (s_busy[check % 3] == 0u)
                break;
            i = int(s_next[check % 3]);
            ++check;
        }
    }
    if (all(lessThan(pixel, ivec2(u_image_size))))
        imageStore(u_color, pixel, acc);
    if (fragments > 0u) {
        add_stat(VF_STAT_FRAGMENTS, fragments);
        add_stat(VF_STAT_SAMPLES, samples);
        add_stat(VF_STAT_SYNTHESES, syntheses);
    }
}
