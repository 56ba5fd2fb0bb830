// ppAO grouping on the GPU (seed 003 §4): every pixel with fragments joins the list of
// the first group whose array holds its depth complexity; pixels deeper than the largest
// array join the last group (resolved page by page when paging is on). The counts come
// back to the CPU with the largest depth (which sets the pages), and each group's resolve
// is dispatched over its list.
// Defines: NUM_GROUPS, GROUP_SIZES (their array sizes, increasing, "8, 16, 32, 64").
#include "abuffer/abuffer_common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

layout(std430, binding = VF_SSBO_PIXEL_LISTS) buffer PixelLists {
    uint pixel_list[]; // group g's pixels from g * u_stride: x | y << 16
};
layout(std430, binding = VF_SSBO_GROUPS) buffer Groups {
    uint max_depth; // the largest depth complexity of any pixel (the pages to resolve)
    uint group_count[NUM_GROUPS]; // the pixels in each group's list
};
uniform uint u_stride;
const uint kGroupSize[NUM_GROUPS] = uint[](GROUP_SIZES);
shared uint s_count[NUM_GROUPS]; // this workgroup's pixels per group
shared uint s_base[NUM_GROUPS];  // where they start in the group's list
shared uint s_max;

void main() {
    // Each workgroup reserves one contiguous run per group, so the resolve's invocations
    // take neighbouring pixels together (one atomic per pixel on the global counters
    // interleaves the tiles that the driver's threads classify at once).
    const uint local = gl_LocalInvocationIndex;
    if (local < uint(NUM_GROUPS))
        s_count[local] = 0u;
    if (local == 0u)
        s_max = 0u;
    barrier();
    const ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    const uint depth = all(lessThan(uvec2(pixel), u_size)) ? pixels[pixel_index(pixel)].depth : 0u;
    int g = NUM_GROUPS - 1;
    for (int i = NUM_GROUPS - 2; i >= 0; --i)
        if (depth <= kGroupSize[i])
            g = i;
    uint slot = 0u;
    if (depth > 0u) {
        slot = atomicAdd(s_count[g], 1u);
        atomicMax(s_max, depth);
    }
    barrier();
    if (local < uint(NUM_GROUPS) && s_count[local] > 0u)
        s_base[local] = atomicAdd(group_count[local], s_count[local]);
    if (local == 0u && s_max > 0u)
        atomicMax(max_depth, s_max);
    barrier();
    if (depth > 0u)
        pixel_list[uint(g) * u_stride + s_base[g] + slot] = uint(pixel.x) | (uint(pixel.y) << 16);
}
