// The A-buffer resolve (seed 003 §3.2-3.4) for the pixels of one ppAO group: the pixel's
// fragments are taken in (t, index) order into a local array of ARRAY_SIZE entries; the
// set of active volumes is kept from the box entries and exits; every interval between
// consecutive fragments is ray-marched through all active volumes on the global grid
// (sample k at (k + 0.5) d, weighted by the share of its step inside the interval, as
// the cell raycaster does), and geometry is blended at its depth.
//
// PAGED (ppDP): each dispatch resolves one page per pixel, the next ARRAY_SIZE fragments
// after the last key taken (selected through a max-heap, then heap-sorted), and carries
// colour, opacity, the active set, t and the last key to the next dispatch in a per-pixel
// state, until a page comes back short: no depth limit. (One page per dispatch, not a loop
// over pages: llvmpipe ends any shader invocation after 65535 loop iterations in all,
// silently, which deep pixels would pass.)
// Without PAGED the first ARRAY_SIZE fragments met in the list are sorted and the rest
// are dropped (the fixed-array configurations).
//
// A dispatch resolves the slots [u_first, u_first + invocations) of the group's list (a
// band of it in an interruptible frame, else all of it); a slot past the list's end does
// nothing.
//
// Defines: ARRAY_SIZE, PAGED, NUM_CLIPS, PERSPECTIVE, WORKGROUP (invocations per workgroup),
// COMPUTE_STAGE and common/volumes.glsl's (the active set is one uint for up to 32 volumes,
// a uvec2 for more).
#include "abuffer/abuffer_common.glsl"
#include "common/pixel_ray.glsl"
#include "common/volumes.glsl"
#include "common/clip_planes.glsl"

layout(local_size_x = WORKGROUP) in;

layout(binding = VF_IMAGE_OUTPUT, rgba32f) uniform writeonly image2D u_output;
layout(std430, binding = VF_SSBO_PIXEL_LISTS) buffer PixelLists {
    uint pixel_list[];
};
layout(std430, binding = VF_SSBO_GROUPS) buffer Groups {
    uint max_depth;
    uint group_count[];
};
#include "common/stat_counters.glsl"

// The set of active volumes: bit i for volume i.
#if NUM_VOLUMES > 32
#define VolumeSet uvec2
bool set_has(uvec2 m, int i) {
    return ((m[i >> 5] >> (i & 31)) & 1u) != 0u;
}
uvec2 set_with(uvec2 m, int i) {
    m[i >> 5] |= 1u << (i & 31);
    return m;
}
uvec2 set_without(uvec2 m, int i) {
    m[i >> 5] &= ~(1u << (i & 31));
    return m;
}
bool set_empty(uvec2 m) {
    return (m.x | m.y) == 0u;
}
uint set_size(uvec2 m) {
    return uint(bitCount(m.x) + bitCount(m.y));
}
uvec2 set_to_words(uvec2 m) {
    return m;
}
uvec2 set_from_words(uvec2 w) {
    return w;
}
#else
#define VolumeSet uint
bool set_has(uint m, int i) {
    return ((m >> i) & 1u) != 0u;
}
uint set_with(uint m, int i) {
    return m | (1u << i);
}
uint set_without(uint m, int i) {
    return m & ~(1u << i);
}
bool set_empty(uint m) {
    return m == 0u;
}
uint set_size(uint m) {
    return uint(bitCount(m));
}
uvec2 set_to_words(uint m) {
    return uvec2(m, 0u);
}
uint set_from_words(uvec2 w) {
    return w.x;
}
#endif

#if PAGED
struct PageState { // 48 bytes (std430)
    vec4 acc;
    uvec2 mask; // the active set's words
    float prev_t;
    uint last_t, last_i; // the last key taken
};
layout(std430, binding = VF_SSBO_PAGE_STATES) buffer PageStates {
    PageState page_state[];
};
uniform uint u_page; // 0: the first page
#endif
uniform uint u_group;
uniform uint u_first; // the first slot of the group's list this dispatch resolves
uniform uint u_stride;
uniform float u_step;

#if NUM_VOLUMES > 0
// layer i: volume i's (first, -last) occupied t
layout(binding = VF_UNIT_BOUNDS) uniform sampler2DArray u_bounds;
uniform bool u_trim_start; // false when the eye is near the occupied region

vec3 g_o[NUM_VOLUMES]; // the ray in each volume's volume coordinates
vec3 g_d[NUM_VOLUMES];
vec2 g_occupied[NUM_VOLUMES]; // the stretch of the ray where volume i can contribute

// The volumes holding the ray's origin (an entry behind the eye is never rasterised).
VolumeSet origin_mask(vec3 origin) {
    VolumeSet mask = VolumeSet(0u);
    for (int i = 0; i < NUM_VOLUMES; ++i)
        if (volume_contains(i, g_o[i]))
            mask = set_with(mask, i);
    for (int i = 0; i < NUM_VOLUMES; ++i)
        if (clipped_away(i, origin))
            mask = set_without(mask, i);
    return mask;
}
#endif

bool saturated(vec4 acc) {
    return terminated_at(acc.a);
}

#if NUM_VOLUMES > 0
void mixed_step(int k, float a, float b, VolumeSet mask, vec3 view_dir, inout vec4 acc,
                inout uint count);
#endif

// Integrates [a, b] through the volumes in `mask`. Steps outside every active volume's
// occupied stretch (which carry no extinction) are skipped, and so are the volumes whose
// stretch misses [a, b]; the weights of the steps still come from [a, b].
void march(float a, float b, VolumeSet mask, vec3 view_dir, inout vec4 acc, inout uint count) {
#if NUM_VOLUMES > 0
    if (set_empty(mask) || !(b > a))
        return;
    float lo = 1e30, hi = -1e30;
    for (int i = 0; i < NUM_VOLUMES; ++i)
        if (set_has(mask, i)) {
            if (g_occupied[i].y < a || g_occupied[i].x > b)
                mask = set_without(mask, i);
            lo = min(lo, g_occupied[i].x);
            hi = max(hi, g_occupied[i].y);
        }
    if (set_empty(mask))
        return;
    const int k0 = int(floor(max(a, lo) / u_step));
    const int k1 = max(int(ceil(min(b, hi) / u_step)), k0);
    int k = k0;
#if NUM_VOLUMES == 1
    // Steps wholly inside [a, b]: the opacity-corrected table and an incremental position,
    // no exp or division. Only for scenes of one volume: the same fast path written once
    // per volume in sibling branches came out wrong on llvmpipe where neighbouring pixels
    // took different branches (each branch alone was right).
    const int inner0 = clamp(int(ceil(a / u_step)), k0, k1);
    const int inner1 = clamp(int(floor(b / u_step)), inner0, k1);
    for (; k < inner0 && !saturated(acc); ++k)
        mixed_step(k, a, b, mask, view_dir, acc, count);
    vec3 p = g_o[0] + ((float(k) + 0.5) * u_step) * g_d[0];
    const int taken = volume_march_steps(0, p, u_step * g_d[0], inner1 - k, 1.0, view_dir, acc);
    k += taken;
    count += uint(taken);
#endif
    for (; k < k1 && !saturated(acc); ++k)
        mixed_step(k, a, b, mask, view_dir, acc, count);
#endif
}

#if NUM_VOLUMES > 0
// Step k of [a, b] through the volumes in `mask`: its extinction weighted by the share of
// the step inside [a, b], extinctions added, emission extinction-weighted.
void mixed_step(int k, float a, float b, VolumeSet mask, vec3 view_dir, inout vec4 acc,
                inout uint count) {
    const float lo = float(k) * u_step;
    const float w = (min(lo + u_step, b) - max(lo, a)) / u_step;
    const float t = lo + 0.5 * u_step;
    float sum_sigma = 0.0;
    vec3 sum_emission = vec3(0.0);
    for (int i = 0; i < NUM_VOLUMES; ++i)
        if (set_has(mask, i)) {
            const vec4 tf = volume_classify(i, g_o[i] + t * g_d[i], view_dir);
            sum_sigma += tf.a;
            sum_emission += tf.a * tf.rgb;
        }
    const float alpha = 1.0 - exp(-sum_sigma * w * u_step);
    const float f = sum_sigma > 1e-6 ? alpha / sum_sigma : w * u_step;
    acc += (1.0 - acc.a) * vec4(sum_emission * f, alpha);
    count += set_size(mask);
}
#endif

// (t, index) keys: t >= 0, so its float bits order as unsigned integers.
bool key_less(uint ta, uint ia, uint tb, uint ib) {
    return ta < tb || (ta == tb && ia < ib);
}

// The page's keys: t bits and pool index.
uint g_key_t[ARRAY_SIZE];
uint g_key_i[ARRAY_SIZE];

#if PAGED
// Puts key (t, i) at the root of the max-heap g_key[0, size) in place of the root, and
// sifts it down to where it belongs.
void heap_sift_down(int size, uint t, uint i) {
    int j = 0;
    for (int c = 1; c < size; c = 2 * j + 1) {
        if (c + 1 < size && key_less(g_key_t[c], g_key_i[c], g_key_t[c + 1], g_key_i[c + 1]))
            ++c;
        if (!key_less(t, i, g_key_t[c], g_key_i[c]))
            break;
        g_key_t[j] = g_key_t[c];
        g_key_i[j] = g_key_i[c];
        j = c;
    }
    g_key_t[j] = t;
    g_key_i[j] = i;
}
#endif

void main() {
    const uint slot = u_first + gl_GlobalInvocationID.x;
    if (slot >= group_count[u_group])
        return;
    const uint packed_pixel = pixel_list[u_group * u_stride + slot];
    const ivec2 pixel = ivec2(packed_pixel & 0xffffu, packed_pixel >> 16);
#if PAGED
    const bool first_page = u_page == 0u;
    if (!first_page && page_state[slot].last_i == kEnd)
        return; // finished on an earlier page
#endif
    vec3 origin, dir;
    pixel_ray_at(vec2(pixel) + 0.5, origin, dir);
    const vec3 view_dir = -dir;
    VolumeSet mask = VolumeSet(0u);
#if NUM_VOLUMES > 0
    for (int i = 0; i < NUM_VOLUMES; ++i) {
        g_o[i] = volume_coord(i, origin);
        g_d[i] = volume_dir(i, dir);
        // Half a step of margin: a step whose centre lies just outside still samples.
        const vec2 b = texelFetch(u_bounds, ivec3(pixel, i), 0).rg;
        g_occupied[i] = vec2(u_trim_start ? b.r - 0.5 * u_step : -1e30, -b.g + 0.5 * u_step);
    }
    mask = origin_mask(origin);
#endif
    const uint head = pixels[pixel_index(pixel)].head;

    vec4 acc = vec4(0.0);
    float prev_t = 0.0;
    uint count = 0u, lost = 0u;
#if PAGED
    uint last_t = 0u, last_i = 0u;
    if (!first_page) {
        const PageState st = page_state[slot];
        acc = st.acc;
        prev_t = st.prev_t;
        mask = set_from_words(st.mask);
        last_t = st.last_t;
        last_i = st.last_i;
    }
    // The page: the ARRAY_SIZE smallest keys after the last one taken, through a max-heap
    // (a page walks the whole list, and deep lists in rasterisation order would make an
    // insertion sort shift most of the array per fragment), then sorted in place.
    int n = 0;
    for (uint f = head; f != kEnd; f = pool[f].next) {
        const uint t = pool[f].t_bits;
        if (!first_page && !key_less(last_t, last_i, t, f))
            continue;
        if (n < ARRAY_SIZE) {
            int j = n++;
            for (; j > 0; j = (j - 1) / 2) {
                const int parent = (j - 1) / 2;
                if (!key_less(g_key_t[parent], g_key_i[parent], t, f))
                    break;
                g_key_t[j] = g_key_t[parent];
                g_key_i[j] = g_key_i[parent];
            }
            g_key_t[j] = t;
            g_key_i[j] = f;
        } else if (key_less(t, f, g_key_t[0], g_key_i[0])) {
            heap_sift_down(n, t, f);
        }
    }
    for (int end = n - 1; end > 0; --end) { // the largest to the end, one by one
        const uint t = g_key_t[end], i = g_key_i[end];
        g_key_t[end] = g_key_t[0];
        g_key_i[end] = g_key_i[0];
        heap_sift_down(end, t, i);
    }
#else
    // The first ARRAY_SIZE fragments met in the list, by insertion; the rest are lost.
    int n = 0;
    for (uint f = head; f != kEnd; f = pool[f].next) {
        if (n == ARRAY_SIZE) {
            ++lost;
            continue;
        }
        const uint t = pool[f].t_bits;
        int j = n++;
        for (; j > 0 && key_less(t, f, g_key_t[j - 1], g_key_i[j - 1]); --j) {
            g_key_t[j] = g_key_t[j - 1];
            g_key_i[j] = g_key_i[j - 1];
        }
        g_key_t[j] = t;
        g_key_i[j] = f;
    }
#endif
    for (int j = 0; j < n && !saturated(acc); ++j) {
        const float t = uintBitsToFloat(g_key_t[j]);
        march(prev_t, t, mask, view_dir, acc, count);
        prev_t = max(prev_t, t);
        const Fragment frag = pool[g_key_i[j]];
        const vec2 ba = unpackHalf2x16(frag.ba);
        if (ba.y >= 0.0) {
            acc += (1.0 - acc.a) * vec4(unpackHalf2x16(frag.rg), ba);
        } else {
            const int code = int(-ba.y + 0.5) - 1; // 2 v (entry) or 2 v + 1 (exit)
            if ((code & 1) == 0)
                mask = set_with(mask, code >> 1);
            else
                mask = set_without(mask, code >> 1);
        }
    }
#if PAGED
    const bool more = n == ARRAY_SIZE && !saturated(acc);
    page_state[slot] = PageState(acc, set_to_words(mask), prev_t, more ? g_key_t[n - 1] : 0u,
                                 more ? g_key_i[n - 1] : kEnd);
    add_stat(VF_STAT_SAMPLES, count);
    if (more)
        return;
#endif
    imageStore(u_output, pixel, acc);
#if !PAGED
    add_stat(VF_STAT_SAMPLES, count);
#endif
    if (lost > 0u)
        add_stat(VF_STAT_DROPPED, lost);
}
