// A frame's counters (samples, rays, ...), spread over STAT_LINES cache lines: an
// invocation adds to the line of its 64x64 pixel tile (fragment stages) or of its
// workgroup (compute), so the driver's threads, which work on different tiles and
// workgroups, do not all take their atomics on one line. Counter c of line l is
// stat_counters[16 l + c]; the renderer sums the lines (render/common/stat_counters.hpp).
// Define COMPUTE_STAGE in compute shaders.
#define STAT_LINES 16u

#include "common/bindings.h"

layout(std430, binding = VF_SSBO_STATS) buffer StatCounters {
    uint stat_counters[]; // STAT_LINES lines of 16
};

void add_stat(uint counter, uint value) {
#ifdef COMPUTE_STAGE
    const uint line = (gl_WorkGroupID.x + 5u * gl_WorkGroupID.y) % STAT_LINES;
#else
    const uvec2 tile = uvec2(gl_FragCoord.xy) / 64u;
    const uint line = (tile.x + 5u * tile.y) % STAT_LINES;
#endif
    atomicAdd(stat_counters[16u * line + counter], value);
}
