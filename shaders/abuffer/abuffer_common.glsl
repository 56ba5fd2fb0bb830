// The A-buffer's fragment pool (seed 003 §3): per-pixel linked lists in one storage
// buffer. A fragment is 16 bytes:
//   x: index of the next fragment of the pixel (kEnd at the list's end)
//   y: t, the ray parameter of the fragment (float bits): distance from the eye, or from
//      the eye plane for orthographic views, as on the global sampling grid
//   z: packHalf2x16(r, g) of a geometry fragment's premultiplied colour
//   w: packHalf2x16(b, a): a >= 0 for geometry (its opacity); a volume box face stores
//      a = -(2 v + 1) for the entry into volume v and -(2 v + 2) for the exit
// The fragment's index in the pool is its stable tie-break key: fragments are ordered by
// (t, index), so fragments at equal depth have a strict order and every page of the
// resolve takes each exactly once.
const uint kEnd = 0xffffffffu;

struct Fragment {
    uint next;
    uint t_bits;
    uint rg;
    uint ba;
};

layout(std430, binding = 1) buffer Pool {
    Fragment pool[];
};

layout(std430, binding = 2) buffer Counter {
    uint fragment_count; // fragments the fill produced (may exceed the capacity)
    uint capacity;       // fragments the pool holds
};
