// Cell-based raycasting over the BSP fusion tree (thesis 002 Algorithm 5): per render
// queue entry, front to back, an exit pass draws the cell's back faces (exit t and the
// opacity so far, per pixel), then a march pass draws its front faces with the shader
// variant for the cell's volume set and blends the segment under the image. One global
// sampling grid for all cells; early termination carried across cells; convex meshes
// (Algorithm 6) as faces of the cells they bound. Renderer name "cell-raycast".
#pragma once

#include <memory>

#include <volfuse/renderer.hpp>

namespace volfuse::render {

std::unique_ptr<Renderer> make_cell_raycast_renderer();

} // namespace volfuse::render
