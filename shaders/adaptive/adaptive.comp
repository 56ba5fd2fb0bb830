// Adaptive sampling in three dimensions (seed 000, Kraus et al., §3; Figures 4, 7 and 8) of
// a lone volume: view-aligned slices one base step apart, sampling points skipped along the
// view rays by the slice-index rule and across each slice by an image pyramid of LMAX + 1
// levels whose finer pixels are synthesised from coarser ones where the oracle allows, and
// pre-integrated segments composited on level 0. The rules are sampling/adaptive_slices.hpp's.
//
// On GL 4.5: one workgroup per TILE x TILE tile of the image walks all the slices that meet
// the tile's rays, front to back. Levels 1..LMAX live in shared memory with an apron of one
// pixel on every side, which the synthesis of the level below reads. The apron's pixels are
// computed by the rule like any other (so twice, by both tiles beside it); a tile's first
// slice is a multiple of 2^LMAX, where every pixel of every level is sampled or synthesised
// afresh, so a tile starting there computes what a walk from slice 0 would.
//
// A slice's work goes in lists, strided over the workgroup's LANES invocations: per level
// from l_slice down, the pixels that take part are synthesised where the oracle allows and
// listed for a sample where it does not, then the list is sampled; level 0 lists its samples
// and, for ACCUMULATECOLOR, every pixel that takes part. Level 0's state lives in shared
// memory too. With one invocation a pixel (a GPU) a list is one turn; on llvmpipe one SIMD
// group of LOCKSTEP lanes takes the tile, so a slice costs its lists' turns: gallivm runs an
// `if` as masked code, and a pixel's branch would cost every group the whole body.
// Barriers: before a slice's pyramid levels, after each list.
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
// Defines: TILE, LANES (invocations a tile; TILE^2 for LMAX 0), LOCKSTEP (1: the LANES are one
// SIMD group of llvmpipe, so no barriers), LMAX (0: every pixel samples every slice, plain
// pre-integrated slicing, one invocation a pixel),
// LEVEL_SIDES and LEVEL_OFFSETS (per level 0..LMAX: its side with the apron and its first
// entry in s_pyramid; level 0's unused), PYRAMID_PIXELS, PERSPECTIVE, NUM_CLIPS, ORACLE,
// PREINTEGRATED 1, COMPUTE_STAGE 1 and common/volumes.glsl's.
#include "common/pixel_ray.glsl"
#include "common/volumes.glsl"
#include "common/clip_planes.glsl"
#include "common/stat_counters.glsl"

layout(local_size_x = LANES) in;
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
shared uint s_next[3]; // the next slice a pixel of the tile takes part in, by visit in turn
#endif
shared uint s_first, s_last; // the slices the tile's rays meet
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

// The segment [i_prev, i] of a pixel's ray (ACCUMULATECOLOR, Figure 8) from value s_prev to
// s, composited under acc: the ray's length inside the box and the clips [z_in, z_out], in
// base steps (table layers are 1 apart); shaded with the gradient at c.
void accumulate(inout vec4 acc, float s_prev, float s, int i_prev, float z, vec2 inside_z,
                float cos_angle, vec3 c, vec3 dir) {
    const float a = u_depth0 + float(i_prev) * u_step;
    const float inside = min(z, inside_z.y) - max(a, inside_z.x);
    if (inside > 0.0) {
        vec4 segment = preintegrated_segment(
            s_prev, s, min(inside / (u_step * cos_angle), float(PREINT_LAYERS - 1)));
        if (kVolumeShaded[0])
            segment = shade_premultiplied(u_volumes[0].shading, segment, volume_gradient(0, c),
                                          -dir);
        acc += (1.0 - acc.a) * segment;
    }
}

// Where `pixel`'s ray lies in the box and the clips: (z_in, z_out, the cos of the ray's
// angle to the view direction). False when it misses them or the pixel is off the image;
// else its slices join the tile's range [s_first, s_last].
bool enter_tile(ivec2 pixel, out vec3 inside) {
    vec3 o, dz, origin, dir;
    volume_ray(vec2(pixel) + 0.5, o, dz, origin, dir);
    const float cos_angle = dot(dir, u_forward);
    const vec2 t = clip_ray_interval(
        0, volume_ray_interval(0, volume_coord(0, origin), volume_dir(0, dir)), origin, dir);
    inside = vec3(t * cos_angle, cos_angle);
    const bool live = all(lessThan(pixel, ivec2(u_image_size))) && inside.y > inside.x;
    if (live) {
        atomicMin(s_first, uint(max(floor((inside.x - u_depth0) / u_step), 0.0)));
        atomicMax(s_last, uint(ceil((inside.y - u_depth0) / u_step)));
    }
    return live;
}

#if LMAX == 0
// Plain pre-integrated slicing: one invocation a pixel, every pixel on every slice; the tile
// checks every 8 slices whether one of its pixels still composites.

void main() {
    const ivec2 tile = (ivec2(gl_WorkGroupID.xy) + ivec2(0, u_tile_row0)) * TILE;
    const uint me = gl_LocalInvocationIndex;
    const ivec2 pixel = tile + ivec2(int(me) % TILE, int(me) / TILE);
    if (me == 0u) {
        s_first = 0xffffffffu;
        s_last = 0u;
        s_busy[0] = s_busy[1] = s_busy[2] = 0u;
    }
    barrier();

    vec3 inside;
    bool live = enter_tile(pixel, inside);
    vec3 o, dz, origin, dir;
    volume_ray(vec2(pixel) + 0.5, o, dz, origin, dir);
    barrier();

    vec4 acc = vec4(0.0);
    uint samples = 0u;
    if (s_first <= s_last) { // uniform: every invocation reads the same after the barrier
        const int first = int(s_first);
        const int last = min(int(s_last), u_last_slice);
        float s_prev = 0.0;
        for (int i = first, check = 0; i <= last;) {
            const float z = u_depth0 + float(i) * u_step;
            if (live) {
                const vec3 c = o + z * dz;
                const float s = sample_at(c).x;
                ++samples;
                if (i > first)
                    accumulate(acc, s_prev, s, i - 1, z, inside.xy, inside.z, c, dir);
                s_prev = s;
                live = !terminated_at(acc.a) && z < inside.y;
            }
            ++i;
            if ((i - first) % 8 != 0)
                continue;
            if (me == 0u)
                s_busy[(check + 1) % 3] = 0u; // last read two checks ago
            if (live)
                s_busy[check % 3] = 1u;
            barrier();
            if (s_busy[check % 3] == 0u)
                break;
            ++check;
        }
    }
    if (all(lessThan(pixel, ivec2(u_image_size))))
        imageStore(u_color, pixel, acc);
    if (samples > 0u) {
        add_stat(VF_STAT_FRAGMENTS, samples);
        add_stat(VF_STAT_SAMPLES, samples);
    }
}
#else
// The adaptive walk with LANES invocations a tile (on llvmpipe one SIMD group: gallivm runs
// every `if` as masked code, so per-pixel branches cost every group their whole body). Each
// pixel's state lives in shared memory; a slice's work goes in lists, each list's items
// strided over the invocations, so that a slice costs about its items, not its pixels.
const int kPixels = TILE * TILE;
#if LOCKSTEP
// One SIMD group of llvmpipe runs the tile as one vector: its lanes' shared-memory writes
// precede their next reads in program order, and a barrier (a coroutine switch there) only
// costs (about half the frame: docs/llvmpipe.md).
#define tile_barrier() memoryBarrierShared()
#else
#define tile_barrier() barrier()
#endif
shared vec4 s_acc[kPixels];
shared vec2 s_value[kPixels];   // (s, d): level 0's value and distance
shared vec2 s_previous[kPixels]; // (s, slice) of the segment's front end; slice -1: none yet
shared vec3 s_inside[kPixels];  // (z_in, z_out, cos of the ray's angle)
shared int s_next0[kPixels];    // the next slice the pixel takes part in; kNever when done
shared int s_next_coarse[PYRAMID_PIXELS];
shared int s_fetch[kPixels];     // the pixels of the current level to sample
shared int s_composite[kPixels]; // the level-0 pixels that take part
// The lists' lengths by visit in turn: [0] level 0's samples, [1] its composites, [l + 1]
// level l's samples (LMAX <= 4, kMaxAdaptiveLmax).
shared uint s_counts[3][6];

// Empties visit v's lists: stores, not a loop (llvmpipe counts a loop's turns, see
// sampling::slice_walk_iterations).
void clear_counts(int v) {
    s_counts[v][0] = s_counts[v][1] = s_counts[v][2] = 0u;
    s_counts[v][3] = s_counts[v][4] = s_counts[v][5] = 0u;
}

void append_fetch(int visit, int list, int q) {
    s_fetch[atomicAdd(s_counts[visit][list], 1u)] = q;
}
void append_composite(int visit, int q) {
    s_composite[atomicAdd(s_counts[visit][1], 1u)] = q;
}

void main() {
    const ivec2 tile = (ivec2(gl_WorkGroupID.xy) + ivec2(0, u_tile_row0)) * TILE;
    const int me = int(gl_LocalInvocationIndex);
    if (me == 0) {
        s_first = 0xffffffffu;
        s_last = 0u;
        s_next[0] = s_next[1] = s_next[2] = uint(kNever);
        s_busy[0] = s_busy[1] = s_busy[2] = 0u;
        clear_counts(0);
        clear_counts(1);
        clear_counts(2);
    }
    tile_barrier();
    for (int q = me; q < kPixels; q += LANES) {
        vec3 inside;
        const bool live = enter_tile(tile + ivec2(q % TILE, q / TILE), inside);
        s_inside[q] = inside;
        s_acc[q] = vec4(0.0);
        s_value[q] = vec2(0.0, 1.0);
        s_previous[q] = vec2(0.0, -1.0);
        s_next0[q] = live ? 0 : kNever; // a live pixel takes part in the first slice
    }
    tile_barrier();

    uint fragments = 0u, samples = 0u, syntheses = 0u;
    if (s_first <= s_last) { // uniform: every invocation reads the same after the barrier
        const int period = 1 << LMAX;
        const int first = int(s_first) / period * period;
        const int last = min((int(s_last) + period - 1) / period * period, u_last_slice);
        for (int q = me; q < PYRAMID_PIXELS; q += LANES)
            s_next_coarse[q] = first;
        int check = 0; // the tile's visits to s_next, s_busy and s_counts
        for (int i = first; i <= last;) {
            const int l_slice = i == 0 ? LMAX : min(findLSB(i), LMAX);
            const float z = u_depth0 + float(i) * u_step;
            const int visit = check % 3;
            if (me == 0)
                clear_counts((check + 1) % 3); // last read two visits ago
            if (l_slice > 0) {
                tile_barrier(); // the previous slice's reads of the pyramid are done
                for (int l = l_slice; l >= 1; --l) {
                    const int side = kSide[l];
                    // The level's pixels that take part: synthesised where the oracle allows,
                    // listed for a sample where it does not.
                    for (int q = me; q < side * side; q += LANES) {
                        const int at = kOffset[l] + q;
                        vec2 v = s_pyramid[at];
                        if (takes_part(v.y, l_slice)) { // else it keeps its stored values
                            ++fragments;
                            bool fetch = true; // on level l_slice: nothing to synthesise from
                            if (l < l_slice) {
                                v = synthesize(l, ivec2(q % side, q / side) - 1);
                                ++syntheses;
                                fetch = v.y < exp2(float(l + 1)) * lateral(z);
                            }
                            if (fetch) {
                                append_fetch(visit, l + 1, q);
                            } else {
                                s_pyramid[at] = v;
                                s_next_coarse[at] = next_slice(i, max(l, distance_level(v.y)));
                            }
                        }
                    }
                    tile_barrier();
                    const int count = int(s_counts[visit][l + 1]);
                    for (int k = me; k < count; k += LANES) {
                        const int q = s_fetch[k];
                        const ivec2 p = ivec2(q % side, q / side) - 1;
                        vec3 po, pdz, porigin, pdir;
                        volume_ray(vec2(tile) + exp2(float(l)) * (vec2(p) + 0.5), po, pdz, porigin,
                                   pdir);
                        const vec2 v = sample_at(po + z * pdz);
                        ++samples;
                        const int at = kOffset[l] + q;
                        s_pyramid[at] = v;
                        s_next_coarse[at] = next_slice(i, max(l, distance_level(v.y)));
                    }
                    tile_barrier();
                }
            }
            // Level 0: the pixels that take part, synthesised or listed for a sample, and all
            // of them listed to composite.
            int next = kNever;
            for (int q = me; q < kPixels; q += LANES) {
                const vec2 v0 = s_value[q];
                if (s_next0[q] != kNever && takes_part(v0.y, l_slice)) {
                    ++fragments;
                    bool fetch = true;
                    if (l_slice > 0) {
                        const vec2 v = synthesize(0, ivec2(q % TILE, q / TILE));
                        s_value[q] = v;
                        ++syntheses;
                        fetch = v.y < 2.0 * lateral(z);
                    }
                    if (fetch)
                        append_fetch(visit, 0, q);
                    append_composite(visit, q);
                } else {
                    next = min(next, s_next0[q]);
                }
            }
            tile_barrier();
            const int fetches = int(s_counts[visit][0]);
            for (int k = me; k < fetches; k += LANES) {
                const int q = s_fetch[k];
                vec3 o, dz, origin, dir;
                volume_ray(vec2(tile + ivec2(q % TILE, q / TILE)) + 0.5, o, dz, origin, dir);
                s_value[q] = sample_at(o + z * dz);
                ++samples;
            }
            tile_barrier();
            const int composites = int(s_counts[visit][1]);
            for (int k = me; k < composites; k += LANES) {
                const int q = s_composite[k];
                const vec2 v = s_value[q];
                const vec2 previous = s_previous[q];
                const vec3 inside = s_inside[q];
                vec4 acc = s_acc[q];
                if (previous.y >= 0.0) {
                    vec3 o, dz, origin, dir;
                    volume_ray(vec2(tile + ivec2(q % TILE, q / TILE)) + 0.5, o, dz, origin, dir);
                    accumulate(acc, previous.x, v.x, int(previous.y), z, inside.xy, inside.z,
                               o + z * dz, dir);
                    s_acc[q] = acc;
                }
                s_previous[q] = vec2(v.x, float(i));
                const bool live = !terminated_at(acc.a) && z < inside.y;
                const int next0 = live ? next_slice(i, distance_level(v.y)) : kNever;
                s_next0[q] = next0;
                next = min(next, next0);
            }
            // The tile goes on to the next slice any of its pixels takes part in, while one of
            // its own pixels still composites (has a next slice: level 0's are folded in so far).
            const bool busy = next != kNever;
            for (int q = me; q < PYRAMID_PIXELS; q += LANES)
                next = min(next, s_next_coarse[q]);
            if (me == 0) {
                s_next[(check + 1) % 3] = uint(kNever); // last read two visits ago
                s_busy[(check + 1) % 3] = 0u;
            }
            atomicMin(s_next[visit], uint(next));
            if (busy)
                s_busy[visit] = 1u;
            tile_barrier();
            if (s_busy[visit] == 0u)
                break;
            i = int(s_next[visit]);
            ++check;
        }
    }
    for (int q = me; q < kPixels; q += LANES) {
        const ivec2 pixel = tile + ivec2(q % TILE, q / TILE);
        if (all(lessThan(pixel, ivec2(u_image_size))))
            imageStore(u_color, pixel, s_acc[q]);
    }
    if (fragments > 0u) {
        add_stat(VF_STAT_FRAGMENTS, fragments);
        add_stat(VF_STAT_SAMPLES, samples);
        add_stat(VF_STAT_SYNTHESES, syntheses);
    }
}
#endif
