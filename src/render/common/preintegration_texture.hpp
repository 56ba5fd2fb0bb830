// A volume's pre-integration tables (transfer/preintegration.hpp) as a 2D texture array for
// shaders/common/volumes.glsl's preintegrated_segment: a layer of a 3D texture per segment
// length, so that a fetch between layers interpolates linearly between their lengths.
#pragma once

#include <string>
#include <vector>

#include <volfuse/scene.hpp>

#include "gl/objects.hpp"

namespace volfuse::render {

inline constexpr int kPreintegrationSize = 256; // table entries per side (PREINT_SIZE)

struct PreintegrationTexture {
    gl::Texture texture; // RGBA32F, kPreintegrationSize^2 x layers
    int layers = 0;
    double ms = 0.0; // the time building the tables took
};

// Tables of the segment `lengths` (world units; layer k has lengths[k]) for `volume`'s
// transfer function.
PreintegrationTexture make_preintegration_texture(const SceneVolume& volume,
                                                  const std::vector<double>& lengths);

// volumes.glsl's PREINTEGRATED (1 when `tables` has a texture and the march `uses` it, else
// 0), PREINT_SIZE and PREINT_LAYERS for `tables`.
std::vector<std::string> preintegration_defines(const PreintegrationTexture& tables,
                                                bool uses = true);
// Binds the texture to VF_UNIT_PREINT; nothing when `tables` has none.
void bind_preintegration(const PreintegrationTexture& tables);

} // namespace volfuse::render
