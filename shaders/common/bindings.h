// The binding table of every renderer: texture units, image units, uniform blocks and
// storage buffers by name. Plain #defines, included by the GLSL sources (embedded like
// them) and by C++ (render/common/bindings.hpp), so the two never disagree.

// Texture units.
#define VF_UNIT_TF 0        // sampler1DArray: layer i = volume i's (rgb, sigma)
#define VF_UNIT_TF_STEP 1   // sampler1DArray: layer i = (alpha_d rgb, alpha_d), d = the step
#define VF_UNIT_BOUNDS 2    // sampler2DArray: layer i = volume i's (first, -last) occupied t
#define VF_UNIT_ATLAS 3      // sampler3D[ATLAS_COUNT]: the volume atlases (units 3..10)
#define VF_MAX_ATLASES 8
#define VF_UNIT_GRADIENTS 11 // sampler3D[ATLAS_COUNT]: the gradient atlas beside each volume
                             //   atlas (units 11..18), for its shaded volumes
#define VF_UNIT_CELL_EXIT 19 // cell raycaster: the exit pass' (t_exit, alpha, cell id, surface)
#define VF_UNIT_ACCUMULATED 20 // the colour accumulated so far: the cell raycaster's exit pass,
                               // the cell slicer's termination mask
#define VF_UNIT_ORACLE 21      // a lone volume's oracle: usampler3D of base steps per cell,
                               // or sampler3D of its texels paired with the reach field
#define VF_UNIT_PREINT 22      // sampler3D: its pre-integration tables, a layer per length

// Image units.
#define VF_IMAGE_OUTPUT 2 // the colour of compute renderers (A-buffer resolve, adaptive)

// Uniform blocks.
#define VF_UBO_VOLUMES 0 // VolumeParams[NUM_VOLUMES] (common/volumes.glsl)

// The frame's counters (common/stat_counters.glsl's slots, read by StatCounters).
#define VF_STAT_SAMPLES 0u  // volume sample positions evaluated
#define VF_STAT_RAYS 1u     // rays marched (raycast); cell segments marched (cell-raycast)
#define VF_STAT_DROPPED 2u  // A-buffer fragments a fixed array left out
#define VF_STAT_FRAGMENTS 3u // adaptive: pixel-level work items
#define VF_STAT_SYNTHESES 4u // adaptive: pyramid pixels synthesised
#define VF_STAT_COUNT 5

// Shader storage buffers.
#define VF_SSBO_STATS 0        // the frame's counters (common/stat_counters.glsl)
#define VF_SSBO_POOL 1         // A-buffer fragment pool
#define VF_SSBO_POOL_COUNTER 2 // A-buffer pool segments' counters
#define VF_SSBO_PIXEL_LISTS 3  // A-buffer ppAO groups' pixel lists
#define VF_SSBO_GROUPS 4       // A-buffer group sizes and largest depth
#define VF_SSBO_PAGE_STATES 5  // A-buffer ppDP per-pixel state between pages
#define VF_SSBO_PIXELS 6       // A-buffer list heads and depth counts
#define VF_SSBO_BRICKS 7       // the bricked volumes' page table (common/volumes.glsl)
