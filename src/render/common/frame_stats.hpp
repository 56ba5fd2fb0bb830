// The end of every GL renderer's frame: the GPU time, program and wall-clock statistics,
// and the check that the frame raised no OpenGL error.
#pragma once

#include <chrono>

#include <volfuse/renderer.hpp>

#include "gl/program.hpp"
#include "render/common/scene_resources.hpp"

namespace volfuse::render {

// Fills frame.stats' gpu_ms (the frame's timer-query time), programs_compiled,
// program_switches and wall_ms (since `start`); throws GlError naming `renderer` when GL
// reports an error.
void finish_frame(Frame& frame, double gpu_ms, const gl::ProgramCache& programs,
                  std::chrono::steady_clock::time_point start, const char* renderer);

// Fills frame.stats' bricks, atlases and volume_bytes from the renderer's volumes, and the
// pyramid levels it drew them from (levels, pyramid_ms, pyramid_bytes).
void add_volume_stats(Frame& frame, const SceneResources& resources);

} // namespace volfuse::render
