// The single-pass GL raycaster: all volumes of a scene marched together over their
// union box on one global sampling grid (shaders/raycast/raycast.frag), with ray start
// and end trimmed to the occupied bricks (render/common/occupancy.hpp). The baseline the
// cell renderers are compared with.
#pragma once

#include <memory>

#include <volfuse/renderer.hpp>

namespace volfuse::render {

// Throws GlError when no OpenGL 4.5 context can be made.
std::unique_ptr<Renderer> make_raycast_renderer();

} // namespace volfuse::render
