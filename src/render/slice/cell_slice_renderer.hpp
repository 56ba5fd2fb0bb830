// Cell-based texture slicing over the BSP fusion tree (thesis 002 Algorithm 4): per render
// queue entry, front to back, the cell's mesh faces towards the eye, then one polygon per
// slab of the view's global slab grid (slab_polygon.hpp: planes perpendicular to the view
// direction at the same depths in every cell, so neighbouring cells' slices meet edge to
// edge), drawn with the shader variant for the cell's volume set and blended under the
// image, then the mesh faces away from the eye (Algorithm 6). Perspective and orthographic.
//
// Early termination: blending cannot stop a pixel, so before each run of slabs a mask pass
// over their footprint marks in the stencil the pixels already at the termination opacity,
// and the slabs after it skip those pixels (early stencil test): termination is decided at
// the cell's start and every 16 slabs, not at every sample. Renderer name "cell-slice".
//
// A scene's lone volume under transfer_function.preintegrated: each slab is the
// pre-integrated segment between the values at its two faces, from one table of the scene
// step (slice/cell_slice.frag); other scenes take a point sample per slab.
//
// Statistics: samples (volume fetches, an atomic counter: two a slab when pre-integrated),
// cells (queue entries that drew something), programs_compiled, program_switches, gpu_ms,
// preintegration_ms (building the table); rays stays 0 (no rays are marched).
#pragma once

#include <memory>

#include <volfuse/renderer.hpp>

namespace volfuse::render {

std::unique_ptr<Renderer> make_cell_slice_renderer();

} // namespace volfuse::render
