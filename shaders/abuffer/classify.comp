// ppAO grouping on the GPU (seed 003 §4): every pixel with fragments joins the list of
// the first group whose array holds its depth complexity; pixels deeper than the largest
// array join the last group (resolved page by page when paging is on). Then one
// invocation writes each group's indirect dispatch arguments.
// Defines: NUM_GROUPS, GROUP_SIZES (their array sizes, increasing, "8, 16, 32, 64"),
// WRITE_ARGS (the second pass).
#if WRITE_ARGS
layout(local_size_x = 1) in;
#else
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 1, r32ui) uniform readonly uimage2D u_depth;
#endif

layout(std430, binding = 3) buffer PixelLists {
    uint pixel_list[]; // group g's pixels from g * u_stride: x | y << 16
};
layout(std430, binding = 4) buffer Groups {
    uint max_depth; // the largest depth complexity of any pixel (the pages to resolve)
    uint group_count[NUM_GROUPS];
    uvec4 group_args[NUM_GROUPS]; // (x, y, z) of glDispatchComputeIndirect, padded to 16 bytes
};
uniform uint u_stride;
const uint kGroupSize[NUM_GROUPS] = uint[](GROUP_SIZES);

void main() {
#if WRITE_ARGS
    for (int g = 0; g < NUM_GROUPS; ++g)
        group_args[g] = uvec4((group_count[g] + 63u) / 64u, 1u, 1u, 0u);
#else
    const ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, imageSize(u_depth))))
        return;
    const uint depth = imageLoad(u_depth, pixel).r;
    if (depth == 0u)
        return;
    int g = NUM_GROUPS - 1;
    for (int i = NUM_GROUPS - 2; i >= 0; --i)
        if (depth <= kGroupSize[i])
            g = i;
    atomicMax(max_depth, depth);
    const uint slot = atomicAdd(group_count[g], 1u);
    pixel_list[uint(g) * u_stride + slot] = uint(pixel.x) | (uint(pixel.y) << 16);
#endif
}
