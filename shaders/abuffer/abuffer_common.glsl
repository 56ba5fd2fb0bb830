// The A-buffer's fragment pool (seed 003 §3): per-pixel linked lists in one storage
// buffer, their heads and counts in another. A fragment is 16 bytes:
//   x: index of the next fragment of the pixel (kEnd at the list's end)
//   y: t, the ray parameter of the fragment (float bits): distance from the eye, or from
//      the eye plane for orthographic views, as on the global sampling grid
//   z: packHalf2x16(r, g) of a geometry fragment's premultiplied colour
//   w: packHalf2x16(b, a): a >= 0 for geometry (its opacity); a volume box face stores
//      a = -(2 v + 1) for the entry into volume v and -(2 v + 2) for the exit
// The fragment's index in the pool is its stable tie-break key: fragments are ordered by
// (t, index), so fragments at equal depth have a strict order and every page of the
// resolve takes each exactly once.
#include "common/bindings.h"

const uint kEnd = 0xffffffffu;

struct Fragment {
    uint next;
    uint t_bits;
    uint rg;
    uint ba;
};

layout(std430, binding = VF_SSBO_POOL) buffer Pool {
    Fragment pool[];
};

// Per pixel, row by row from the bottom: the head of its list and its fragment count
// (next to each other: the fill's two atomics per fragment touch one cache line).
struct PixelEntry {
    uint head;  // kEnd for an empty list
    uint depth; // fragments the fill produced for the pixel (its depth complexity)
};
layout(std430, binding = VF_SSBO_PIXELS) buffer Pixels {
    PixelEntry pixels[];
};
uniform uvec2 u_size; // the image's width and height

uint pixel_index(ivec2 pixel) {
    return uint(pixel.y) * u_size.x + uint(pixel.x);
}

// The pool is cut into FILL_SEGMENTS segments of `capacity` fragments, each with its own
// counter; a fragment takes the segment of its 64x64 tile (a checkerboard for two), so
// rasteriser threads working on neighbouring tiles do not write into the same cache lines
// (llvmpipe: 1.3-1.8x faster fills of millions of fragments with two threads).
layout(std430, binding = VF_SSBO_POOL_COUNTER) buffer Counter {
    uint capacity;         // fragments one segment holds
    uint capacity_line[15]; // (the rest of its cache line: the counters change, it does not)
    uint segment_count[];  // at 16 s (64 bytes apart): the fragments segment s was given,
                           // which may exceed the capacity
};
