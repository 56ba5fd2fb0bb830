// Frame statistics shared by the GL renderers (see frame_stats.hpp).
#include "render/common/frame_stats.hpp"

#include <string>

#include <volfuse/error.hpp>

namespace volfuse::render {

void finish_frame(Frame& frame, double gpu_ms, const gl::ProgramCache& programs,
                  std::chrono::steady_clock::time_point start, const char* renderer) {
    frame.stats.gpu_ms = gpu_ms;
    frame.stats.programs_compiled = programs.compiled();
    frame.stats.program_switches = programs.switches();
    frame.stats.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (GLenum err = glGetError(); err != GL_NO_ERROR)
        throw GlError(std::string(renderer) + ": OpenGL error " + std::to_string(err) +
                      " during the frame");
}

void add_volume_stats(Frame& frame, const SceneResources& resources) {
    const VolumeAtlas& volumes = resources.atlas();
    const ResidentScene& resident = resources.resident();
    frame.stats.bricks = std::uint64_t(volumes.bricks());
    frame.stats.atlases = volumes.atlases();
    frame.stats.volume_bytes = std::uint64_t(volumes.bytes());
    frame.stats.levels = resident.levels();
    frame.stats.brick_levels = resident.brick_levels();
    frame.stats.pyramid_ms = resident.pyramid_ms();
    frame.stats.pyramid_bytes = resident.pyramid_bytes();
}

} // namespace volfuse::render
