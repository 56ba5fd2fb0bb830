// The adaptive renderer of seed 000 (Kraus et al., "Adaptive sampling in three dimensions"):
// a lone volume through view-aligned slices, sampling points skipped along the rays and
// across the image by a sampling-distance oracle (sampling/oracle.hpp), the rest
// synthesised on an image pyramid, and pre-integrated segments composited
// (shaders/adaptive/adaptive.comp states the method). render.adaptive.lmax 0 is plain
// pre-integrated slicing on the same slices.
#pragma once

#include <memory>

#include <volfuse/renderer.hpp>

namespace volfuse::render {

// Throws GlError when no OpenGL 4.5 context can be made.
std::unique_ptr<Renderer> make_adaptive_renderer();

} // namespace volfuse::render
