// The A-buffer hybrid renderer of seed 003 ("abuffer"): per-pixel linked lists of shaded
// mesh fragments and volume-box entry/exit fragments in one storage-buffer pool, filled in
// one pass that also counts each pixel's depth; pixels grouped by depth complexity on the
// GPU (ppAO) and each group resolved by a compute variant with a local array of that
// size; pixels deeper than the largest array resolved page by page (ppDP). The resolve
// walks fragments in (depth, index) order, keeps the set of active volumes (at most 32)
// and ray-marches every interval through them on the global sampling grid. The pool is
// sized from the fill's own count: an overflow is detected and the fill redone with a
// pool of the counted size, never dropping a fragment. An interruptible frame
// (Renderer::render_interruptible) stops between the stages and between bands of each
// group's pixels in the resolve.
#pragma once

#include <memory>

#include <volfuse/renderer.hpp>

namespace volfuse::render {

std::unique_ptr<Renderer> make_abuffer_renderer();

} // namespace volfuse::render
