// Cell-based raycasting over the BSP fusion tree (thesis 002 Algorithm 5): per render
// queue entry, front to back, an exit pass draws the cell's back faces (exit t and the
// opacity so far, per pixel), then a march pass draws its front faces with the shader
// variant for the cell's volume set and blends the segment under the image. One global
// sampling grid for all cells; early termination carried across cells; convex meshes
// (Algorithm 6) as faces of the cells they bound. Renderer name "cell-raycast".
//
// A scene's lone volume is marched as the single-pass raycaster marches it, under
// render.oracle and transfer_function.preintegrated (the same oracle texture and tables,
// oracle_ms and preintegration_ms in the stats), in every cell that holds it and no mesh
// surface; cells with a mesh surface, and scenes of several volumes, take every step by
// point samples.
#pragma once

#include <memory>

#include <volfuse/renderer.hpp>

namespace volfuse::render {

std::unique_ptr<Renderer> make_cell_raycast_renderer();

} // namespace volfuse::render
