// The one sampling module of every renderer: a scene's volumes as bricks in atlases
// (render/common/volume_atlas.hpp), their value fetch, classification, gradient, transfer
// function lookup, the early-termination threshold, and the march of a lone volume's whole
// steps by per-brick segments.
//
// A volume is sampled at "volume coordinates" c = volume_coord(i, world point): atlas
// texture coordinates for a volume kept whole, index space for a bricked one (where the
// brick, and so the atlas position, depends on c). Fetches clamp c to the centres of the
// edge voxels (DESIGN.md §1's clamp-to-edge reconstruction); volume_texel_inside skips the
// clamp for a whole volume when c lies inside its box, where the brick's apron of edge
// voxels gives the same value.
//
// With ORACLE 1 (the raycasters' lone volume under render.oracle) volume_march_steps takes
// the steps the sampling-distance oracle allows (sampling/oracle.hpp), u_oracle, each one
// sample at its centre standing for its whole length; with ORACLE 3 (a whole lone volume of
// at most 256 voxels an axis) from the paired texture, whose one fetch gives both a step's
// value and its length, the sample at the step's start; ORACLE 2 is the depth oracle. With
// PREINTEGRATED 1 (the lone volume's transfer_function.preintegrated) each step is instead
// the pre-integrated segment between the values at its two ends (u_preint: PREINT_LAYERS
// tables, one per length, PREINT_SIZE entries a side), one new fetch a step. The adaptive renderer (adaptive/adaptive.comp) uses
// the oracle's and the tables' functions for its own walk, the cell slicer
// (slice/cell_slice.frag) preintegrated_shaded for each slab.
//
// Defines (VolumeAtlas::defines()): NUM_VOLUMES (0: terminated_at only), ATLAS_COUNT, and
// one entry per volume in VOLUME_ATLAS (its atlas), VOLUME_BRICKED, VOLUME_SHADED and
// VOLUME_GRADIENTS (whether it has gradient bricks); TF_SIZE, TERMINATION_ALPHA and
// EARLY_TERMINATION (0 or 1). Every fetch is textureLod(.., 0): the atlases have one level,
// and llvmpipe computes implicit derivatives in loops at a cost.
#include "common/bindings.h"
#include "common/shading.glsl"

#ifndef ORACLE
#define ORACLE 0
#endif
#ifndef PREINTEGRATED
#define PREINTEGRATED 0
#endif

// True when accumulated opacity `alpha` ends the ray.
bool terminated_at(float alpha) {
    return EARLY_TERMINATION != 0 && alpha >= TERMINATION_ALPHA;
}

#if NUM_VOLUMES > 0
struct VolumeParams {
    mat4 coord_from_world; // world -> volume coordinates
    mat3 normal_from_index; // world gradient from index-space central differences
    vec4 coord_lo;          // whole: the atlas coordinate of voxel 0's centre; bricked: 0
    vec4 coord_hi;          // whole: of voxel dims - 1; bricked: dims - 1
    vec4 texel;             // one voxel along each axis in volume coordinates
    vec4 value_map;         // xy: s = clamp(texel * x + y, 0, 1)
    vec4 shading;           // ambient, diffuse, specular, shininess
    ivec4 bricks;           // xyz: bricks per axis; w: the volume's first page-table entry
    vec4 brick_scale;       // xyz: 1 / core voxels per brick
};

layout(std140, binding = VF_UBO_VOLUMES) uniform Volumes {
    VolumeParams u_volumes[NUM_VOLUMES];
    vec4 u_atlas_scale[VF_MAX_ATLASES]; // xyz: 1 / atlas a's texels per axis
};
// Per level-0 brick of a paged volume: index position q in the brick lies at atlas texel
// q * level.xyz + place.xyz of atlas place.w (a volume's bricks may lie in several); level.xyz
// is 2^-l for a brick drawn from pyramid level l. An empty brick (place.w < 0: no sample in it
// can be seen) reads level.w everywhere.
struct BrickEntry {
    vec4 place;
    vec4 level;
};
layout(std430, binding = VF_SSBO_BRICKS) readonly buffer Bricks {
    BrickEntry brick_entry[];
};
layout(binding = VF_UNIT_ATLAS) uniform sampler3D u_atlas[ATLAS_COUNT];
// Beside each atlas, the gradients of its shaded volumes: (s(+1) - s(-1)) per index axis.
layout(binding = VF_UNIT_GRADIENTS) uniform sampler3D u_gradients[ATLAS_COUNT];
layout(binding = VF_UNIT_TF) uniform sampler1DArray u_tf;      // layer i: volume i's (rgb, sigma)
layout(binding = VF_UNIT_TF_STEP) uniform sampler1DArray u_tf_step; // (alpha_d rgb, alpha_d)

const int kVolumeAtlas[NUM_VOLUMES] = int[](VOLUME_ATLAS);
const bool kVolumeBricked[NUM_VOLUMES] = bool[](VOLUME_BRICKED);
const bool kVolumeShaded[NUM_VOLUMES] = bool[](VOLUME_SHADED);
const bool kVolumeGradients[NUM_VOLUMES] = bool[](VOLUME_GRADIENTS);

const float kTfScale = float(TF_SIZE - 1) / float(TF_SIZE);
const float kTfOffset = 0.5 / float(TF_SIZE);

vec3 volume_coord(int i, vec3 world) {
    return (u_volumes[i].coord_from_world * vec4(world, 1.0)).xyz;
}
vec3 volume_dir(int i, vec3 world_dir) {
    return (u_volumes[i].coord_from_world * vec4(world_dir, 0.0)).xyz;
}

vec3 clamp_coord(int i, vec3 c) {
    return clamp(c, u_volumes[i].coord_lo.xyz, u_volumes[i].coord_hi.xyz);
}

// The atlas of whole volume i. With one atlas, index 0 whatever i is: an index the compiler
// cannot resolve (the per-count cells' uniform slots) made llvmpipe's march 3x slower.
#if ATLAS_COUNT == 1
#define VF_ATLAS_OF(i) 0
#else
#define VF_ATLAS_OF(i) kVolumeAtlas[i]
#endif

float atlas_fetch(int i, vec3 u) {
    return textureLod(u_atlas[VF_ATLAS_OF(i)], u, 0.0).r;
}

// The page-table entry of the brick holding clamped index position q of paged volume i.
BrickEntry brick_entry_of(int i, vec3 q) {
    const ivec3 grid = u_volumes[i].bricks.xyz;
    const ivec3 b = min(ivec3(q * u_volumes[i].brick_scale.xyz), grid - 1);
    return brick_entry[u_volumes[i].bricks.w + b.x + grid.x * (b.y + grid.y * b.z)];
}

// A fetch from atlas `a` (a page-table entry's w) of the value or the gradient atlases: one
// branch per atlas, each with a constant sampler index (GLSL 4.50 indexes sampler arrays
// only with dynamically uniform values, and a brick's atlas varies from pixel to pixel).
#if ATLAS_COUNT == 1
#define VF_FETCH_IN(atlases, a, u, result) result = textureLod(atlases[0], u, 0.0)
#else
#define VF_FETCH_IN(atlases, a, u, result)                                                      \
    for (int k = 0; k < ATLAS_COUNT; ++k)                                                      \
        if (float(k) == (a))                                                                   \
            result = textureLod(atlases[k], u, 0.0);
#endif

// Atlas coordinates of index position q (clamped) in brick `entry`.
vec3 brick_coord(vec3 q, BrickEntry entry) {
    return (q * entry.level.xyz + entry.place.xyz) * u_atlas_scale[max(int(entry.place.w), 0)].xyz;
}

float bricked_texel(int i, vec3 q, BrickEntry entry, vec3 d) {
    if (entry.place.w < 0.0)
        return entry.level.w;
    vec4 texel = vec4(0.0);
    VF_FETCH_IN(u_atlas, entry.place.w, brick_coord(clamp_coord(i, q + d), entry), texel);
    return texel.r;
}

// The texel value of volume i at volume coordinates c, clamped to the edge voxel.
float volume_texel(int i, vec3 c) {
    const vec3 q = clamp_coord(i, c);
    if (kVolumeBricked[i])
        return bricked_texel(i, q, brick_entry_of(i, q), vec3(0.0));
    return atlas_fetch(i, q);
}

// The same for c inside the volume's box.
float volume_texel_inside(int i, vec3 c) {
    if (kVolumeBricked[i])
        return volume_texel(i, c);
    return atlas_fetch(i, c);
}

// s in [0, 1] from a texel value, under the volume's window.
float volume_s_of(int i, float texel) {
    return clamp(texel * u_volumes[i].value_map.x + u_volumes[i].value_map.y, 0.0, 1.0);
}
float volume_s(int i, vec3 c) {
    return volume_s_of(i, volume_texel(i, c));
}

// World gradient of s at volume coordinates c (shading.hpp's definition: central
// differences one voxel apart, each neighbour clamped to the edge voxel). With a gradient
// brick one fetch of it (the trilinear interpolation of the voxels' central differences,
// which is the same); else six fetches of the value brick. A bricked volume takes them
// from the brick of c, whose apron holds them.
vec3 volume_gradient(int i, vec3 c) {
    const vec3 q = clamp_coord(i, c);
    vec4 g = vec4(0.0);
    if (kVolumeBricked[i]) {
        const BrickEntry entry = brick_entry_of(i, q);
        if (entry.place.w < 0.0)
            return vec3(0.0);
        if (kVolumeGradients[i]) {
            VF_FETCH_IN(u_gradients, entry.place.w, brick_coord(q, entry), g);
            g.xyz *= entry.level.xyz; // a level's differences are 2^l voxels apart
        } else { // one voxel of the brick's level apart
            const vec3 e = 1.0 / entry.level.xyz;
#define VF_S_AT(d) volume_s_of(i, bricked_texel(i, q, entry, d))
            g.xyz = vec3(VF_S_AT(vec3(e.x, 0, 0)) - VF_S_AT(vec3(-e.x, 0, 0)),
                         VF_S_AT(vec3(0, e.y, 0)) - VF_S_AT(vec3(0, -e.y, 0)),
                         VF_S_AT(vec3(0, 0, e.z)) - VF_S_AT(vec3(0, 0, -e.z))) *
                    entry.level.xyz;
#undef VF_S_AT
        }
        return u_volumes[i].normal_from_index * (0.5 * g.xyz);
    }
    if (kVolumeGradients[i]) {
        g = textureLod(u_gradients[VF_ATLAS_OF(i)], q, 0.0);
        return u_volumes[i].normal_from_index * (0.5 * g.xyz);
    }
    const vec3 e = u_volumes[i].texel.xyz;
#define VF_S_AT(d) volume_s_of(i, atlas_fetch(i, clamp_coord(i, q + (d))))
    g.xyz = vec3(VF_S_AT(vec3(e.x, 0, 0)) - VF_S_AT(vec3(-e.x, 0, 0)),
                 VF_S_AT(vec3(0, e.y, 0)) - VF_S_AT(vec3(0, -e.y, 0)),
                 VF_S_AT(vec3(0, 0, e.z)) - VF_S_AT(vec3(0, 0, -e.z)));
#undef VF_S_AT
    return u_volumes[i].normal_from_index * (0.5 * g.xyz);
}

// (rgb, sigma) of TF layer `layer` at s.
vec4 tf_lookup(float s, float layer) {
    return textureLod(u_tf, vec2(s * kTfScale + kTfOffset, layer), 0.0);
}

// The classified and (when the volume is shaded) lit (rgb, sigma) of volume i at c.
vec4 volume_classify(int i, vec3 c, vec3 view_dir) {
    vec4 tf = tf_lookup(volume_s(i, c), float(i));
    if (kVolumeShaded[i])
        tf.rgb = shade(u_volumes[i].shading, tf.rgb, volume_gradient(i, c), view_dir);
    return tf;
}

// The opacity-corrected sample for one whole step of the table's step length, at c inside
// the box of volume i: premultiplied (alpha_d rgb, alpha_d), lit when the volume is shaded.
// tf_map folds the window and the table's texel-centre mapping into one multiply-add:
// coordinate = clamp(texel * x + y, kTfOffset, 1 - kTfOffset) (volume_step_map).
vec2 volume_step_map(int i) {
    return u_volumes[i].value_map.xy * kTfScale + vec2(0.0, kTfOffset);
}
// `layer`: the step table's layer, volume i's own (float(i)) for one step. step_sample_of
// takes the texel value at c, fetched already.
vec4 step_sample_of(int i, float texel, vec3 c, vec2 tf_map, vec3 view_dir, float layer) {
    const float u = clamp(texel * tf_map.x + tf_map.y, kTfOffset, 1.0 - kTfOffset);
    vec4 s = textureLod(u_tf_step, vec2(u, layer), 0.0);
    if (kVolumeShaded[i])
        s = shade_premultiplied(u_volumes[i].shading, s, volume_gradient(i, c), view_dir);
    return s;
}
vec4 volume_step_sample(int i, vec3 c, vec2 tf_map, vec3 view_dir, float layer) {
    return step_sample_of(i, volume_texel_inside(i, c), c, tf_map, view_dir, layer);
}

// Per-brick segments of a bricked volume: within one brick, volume (index) coordinates map
// to its atlas affinely, so a ray's steps through the brick need no page-table lookup.
// brick_segment gives, for index position q (inside the volume's box) and the step dq, the
// brick's entry and how many steps from q on stay in the brick's core (the first and last
// bricks of an axis reach to the box's faces): at least 1, since q itself lies in it up to
// rounding, which the apron covers.
int brick_segment(int i, vec3 q, vec3 dq, out BrickEntry entry) {
    const vec3 qc = clamp_coord(i, q);
    const ivec3 grid = u_volumes[i].bricks.xyz;
    const ivec3 b = min(ivec3(qc * u_volumes[i].brick_scale.xyz), grid - 1);
    entry = brick_entry[u_volumes[i].bricks.w + b.x + grid.x * (b.y + grid.y * b.z)];
    const vec3 core = 1.0 / u_volumes[i].brick_scale.xyz;
    // Never a division by zero: llvmpipe compiles with fast math, under which the infinity
    // of x / 0 (even one that mix() then discards) made min() below return garbage, and an
    // axis-aligned orthographic view marched bricks in segments of one or two steps. An
    // axis the ray does not move along gets a tiny positive step instead (its bound on the
    // far side, a count beyond any ray), and the count is capped before the int conversion.
    const vec3 lo = mix(vec3(b) * core, vec3(-1e6), equal(b, ivec3(0)));
    const vec3 hi = mix(vec3(b + 1) * core, vec3(1e6), equal(b, grid - 1));
    const vec3 safe = mix(dq, vec3(1e-20), equal(dq, vec3(0.0)));
    const vec3 bound = mix(lo, hi, greaterThan(safe, vec3(0.0)));
    const vec3 steps = (bound - q) / safe;
    return max(int(floor(min(min(min(steps.x, steps.y), steps.z), 1e9))) + 1, 1);
}

// The sample for one whole step at index position q of bricked volume i, at atlas
// coordinates u in brick `entry` (brick_segment's): as volume_step_sample.
vec4 brick_step_sample(int i, vec3 q, vec3 u, BrickEntry entry, vec2 tf_map, vec3 view_dir,
                       float layer) {
    const float atlas = entry.place.w;
    vec4 texel = vec4(0.0);
    VF_FETCH_IN(u_atlas, atlas, u, texel);
    const float coord = clamp(texel.r * tf_map.x + tf_map.y, kTfOffset, 1.0 - kTfOffset);
    vec4 s = textureLod(u_tf_step, vec2(coord, layer), 0.0);
    if (kVolumeShaded[i]) {
        vec3 g;
        if (kVolumeGradients[i]) {
            vec4 stored = vec4(0.0);
            VF_FETCH_IN(u_gradients, atlas, u, stored);
            g = u_volumes[i].normal_from_index * (0.5 * stored.xyz * entry.level.xyz);
        } else {
            g = volume_gradient(i, q); // its neighbours need clamping at the volume's faces
        }
        s = shade_premultiplied(u_volumes[i].shading, s, g, view_dir);
    }
    return s;
}

// The premultiplied sample (rgb, alpha) of a length of medium made the sample of m times
// that length of the same medium: alpha = 1 - (1 - alpha)^m, the colour scaled with it.
vec4 lengthen_step(vec4 s, float m) {
    if (m == 1.0 || s.a <= 0.0)
        return s;
    return s * ((1.0 - pow(max(1.0 - s.a, 0.0), m)) / s.a);
}

// Steps volume_march_steps left unsampled: the oracle's longer steps stood for them.
int g_steps_skipped = 0;

#if ORACLE
// The step table's layer for m base steps of volume 0, the oracle's lone volume: its own for
// one step, then (render/common/gpu_volume.hpp) one a length of 2 … 2^lmax steps after the
// scene's volumes, opacity-corrected for it (no exponential a sample).
float oracle_step_layer(int m) {
    return m == 1 ? 0.0 : float(NUM_VOLUMES + m - 2);
}
#endif

#if ORACLE == 1
layout(binding = VF_UNIT_ORACLE) uniform usampler3D u_oracle; // volume 0: base steps per cell
uniform vec3 u_oracle_scale;  // volume coordinates -> cell coordinates: c * scale + offset
uniform vec3 u_oracle_offset;

// The base steps the oracle allows from volume coordinates c of volume 0.
int oracle_steps(vec3 c) {
    const ivec3 cells = textureSize(u_oracle, 0);
    const ivec3 cell = clamp(ivec3(floor(c * u_oracle_scale + u_oracle_offset)), ivec3(0),
                             cells - 1);
    return int(texelFetch(u_oracle, cell, 0).r);
}
#elif ORACLE == 3
// The paired oracle (render/common/oracle_texture.hpp): volume 0's texels in red and the
// oracle's reach field (sampling/oracle.hpp) in green, one trilinear fetch for both.
layout(binding = VF_UNIT_ORACLE) uniform sampler3D u_oracle;
uniform vec3 u_oracle_scale; // volume coordinates -> paired coordinates: c * scale + offset
uniform vec3 u_oracle_offset;
uniform vec2 u_oracle_reach; // steps = floor(green * x - y): x the field's range, y its margin
uniform int u_oracle_longest;

// Paired coordinates of volume coordinates c; (texel value, reach) of volume 0 there.
vec3 oracle_paired_coord(vec3 c) {
    return c * u_oracle_scale + u_oracle_offset;
}
vec2 oracle_pair(vec3 q) {
    return textureLod(u_oracle, q, 0.0).rg;
}
int oracle_steps_of(float reach) {
    return clamp(int(reach * u_oracle_reach.x - u_oracle_reach.y), 1, u_oracle_longest);
}
int oracle_steps(vec3 c) {
    return oracle_steps_of(oracle_pair(oracle_paired_coord(c)).g);
}
#elif ORACLE == 2
// The depth oracle (render/common/oracle_texture.cpp): dot(xyz, c) + w ramps from 0 at the
// front of volume 0's box to u_oracle_longest (2^lmax) at its back along the view direction.
uniform vec4 u_oracle_depth;
uniform int u_oracle_longest;

int oracle_steps(vec3 c) {
    return clamp(1 + int(floor(dot(u_oracle_depth.xyz, c) + u_oracle_depth.w)), 1,
                 u_oracle_longest);
}
#endif

#if PREINTEGRATED
// Volume 0's tables, a layer per segment length (PREINT_LAYERS of them): the raycasters'
// layer l is 2^l steps, the adaptive renderer's layer m is m steps, the cell slicer's one
// layer one step.
layout(binding = VF_UNIT_PREINT) uniform sampler3D u_preint;

// The premultiplied segment from s_front to s_back of table `layer`'s length; between two
// layers, linearly interpolated between theirs.
vec4 preintegrated_segment(float s_front, float s_back, float layer) {
    const float scale = float(PREINT_SIZE - 1) / float(PREINT_SIZE);
    const float offset = 0.5 / float(PREINT_SIZE);
    return textureLod(u_preint,
                      vec3(vec2(s_front, s_back) * scale + offset,
                           (layer + 0.5) * (1.0 / float(PREINT_LAYERS))),
                      0.0);
}

// preintegrated_segment lit, when volume i is shaded, with the gradient at volume
// coordinates c (the segment's centre).
vec4 preintegrated_shaded(int i, float s_front, float s_back, float layer, vec3 c,
                          vec3 view_dir) {
    const vec4 segment = preintegrated_segment(s_front, s_back, layer);
    if (kVolumeShaded[i])
        return shade_premultiplied(u_volumes[i].shading, segment, volume_gradient(i, c), view_dir);
    return segment;
}

// volume_march_steps by pre-integrated segments: step [k, k + m) from the value at its
// start to the value at its end (m from the oracle, rounded down to a power of two, or 1),
// each end fetched once (through the page table when bricked); shaded with the gradient at
// the segment's centre.
int volume_march_preintegrated(int i, inout vec3 p, vec3 dp, int count, float keep,
                               vec3 view_dir, inout vec4 acc) {
    int k = 0;
    float front = volume_s(i, p - 0.5 * dp);
    while (k < count && !terminated_at(1.0 - keep * (1.0 - acc.a))) {
        int level = 0;
#if ORACLE
        const int allowed = min(oracle_steps(p), count - k);
        level = allowed >= 8 ? 3 : allowed >= 4 ? 2 : allowed >= 2 ? 1 : 0;
#endif
        const int m = 1 << level;
        const float back = volume_s(i, p + (float(m) - 0.5) * dp);
        acc += (1.0 - acc.a) * preintegrated_shaded(i, front, back, float(level),
                                                    p + 0.5 * float(m - 1) * dp, view_dir);
        front = back;
        k += m;
        p += float(m) * dp;
        g_steps_skipped += m - 1;
    }
    return k;
}
#endif

// Marches up to `count` whole steps of the step table's length through volume i alone,
// from volume coordinates p (inside its box) in steps of dp, compositing front to back into
// acc until the ray's opacity 1 - keep (1 - acc.a) ends it (keep: the transmittance in
// front of acc; 1 when acc is the whole ray). A bricked volume goes by per-brick segments:
// one page-table lookup per brick crossed, affine atlas coordinates within it. Returns the
// steps taken; p is left after the last.
int volume_march_steps(int i, inout vec3 p, vec3 dp, int count, float keep, vec3 view_dir,
                       inout vec4 acc) {
#if PREINTEGRATED
    return volume_march_preintegrated(i, p, dp, count, keep, view_dir, acc);
#endif
    const vec2 tf_map = volume_step_map(i);
    int k = 0;
    if (kVolumeBricked[i]) {
        while (k < count && !terminated_at(1.0 - keep * (1.0 - acc.a))) {
            BrickEntry entry;
            const int steps = min(brick_segment(i, p, dp, entry), count - k);
            if (entry.place.w < 0.0) { // no sample in an empty brick adds anything
                k += steps;
                p += float(steps) * dp;
                continue;
            }
            const vec3 scale = u_atlas_scale[int(entry.place.w)].xyz;
            vec3 u = brick_coord(p, entry);
            const vec3 du = dp * entry.level.xyz * scale;
            int s = 0;
#if ORACLE
            while (s < steps && !terminated_at(1.0 - keep * (1.0 - acc.a))) {
                const int m = min(oracle_steps(p + float(s) * dp), steps - s);
                const float centre = 0.5 * float(m - 1);
                acc += (1.0 - acc.a) * brick_step_sample(i, p + (float(s) + centre) * dp,
                                                         u + centre * du, entry, tf_map,
                                                         view_dir, oracle_step_layer(m));
                s += m;
                u += float(m) * du;
                g_steps_skipped += m - 1;
            }
#else
            for (; s < steps && !terminated_at(1.0 - keep * (1.0 - acc.a)); ++s, u += du)
                acc += (1.0 - acc.a) *
                       brick_step_sample(i, p + float(s) * dp, u, entry, tf_map, view_dir, float(i));
#endif
            k += s;
            p += float(s) * dp;
        }
        return k;
    }
#if ORACLE == 3
    // One fetch gives the value at p and the steps it may stand for, so a step is sampled at
    // its first base step's centre rather than at its own: the same where the oracle lets it
    // be longer than one, as the medium changes too little there to tell. The ray goes in
    // paired coordinates (mapping each point there cost llvmpipe 12 %); its volume
    // coordinates, which only shading reads, follow from k.
    vec3 q = oracle_paired_coord(p);
    const vec3 dq = dp * u_oracle_scale, p0 = p;
    while (k < count && !terminated_at(1.0 - keep * (1.0 - acc.a))) {
        const vec2 pair = oracle_pair(q);
        const int m = min(oracle_steps_of(pair.g), count - k);
        acc += (1.0 - acc.a) * step_sample_of(i, pair.r, p0 + float(k) * dp, tf_map, view_dir,
                                              oracle_step_layer(m));
        k += m;
        q += float(m) * dq;
        g_steps_skipped += m - 1;
    }
    p = p0 + float(k) * dp;
#elif ORACLE
    while (k < count && !terminated_at(1.0 - keep * (1.0 - acc.a))) {
        const int m = min(oracle_steps(p), count - k);
        acc += (1.0 - acc.a) * volume_step_sample(i, p + 0.5 * float(m - 1) * dp, tf_map,
                                                  view_dir, oracle_step_layer(m));
        k += m;
        p += float(m) * dp;
        g_steps_skipped += m - 1;
    }
#else
    for (; k < count && !terminated_at(1.0 - keep * (1.0 - acc.a)); ++k, p += dp)
        acc += (1.0 - acc.a) * volume_step_sample(i, p, tf_map, view_dir, float(i));
#endif
    return k;
}

// The ray parameter interval [t_in, t_out] of the ray o + t d (volume coordinates of
// volume i) inside the volume's box, index [-0.5, dims - 0.5]; t_in >= 0. Empty when
// t_out <= t_in.
vec2 volume_ray_interval(int i, vec3 o, vec3 d) {
    const vec3 half_texel = 0.5 * u_volumes[i].texel.xyz;
    const vec3 lo = u_volumes[i].coord_lo.xyz - half_texel;
    const vec3 hi = u_volumes[i].coord_hi.xyz + half_texel;
    const vec3 inv = 1.0 / mix(d, vec3(1e-20), equal(d, vec3(0.0)));
    const vec3 ta = (lo - o) * inv, tb = (hi - o) * inv;
    const vec3 tn = min(ta, tb), tf = max(ta, tb);
    return vec2(max(max(max(tn.x, tn.y), tn.z), 0.0), min(min(tf.x, tf.y), tf.z));
}

// True when volume coordinates c of volume i lie in its box.
bool volume_contains(int i, vec3 c) {
    const vec3 half_texel = 0.5 * u_volumes[i].texel.xyz;
    return all(greaterThanEqual(c, u_volumes[i].coord_lo.xyz - half_texel)) &&
           all(lessThanEqual(c, u_volumes[i].coord_hi.xyz + half_texel));
}
#endif
