// A volume's pre-integration tables (transfer/preintegration.hpp) as a 2D texture array for
// shaders/common/volumes.glsl's PREINTEGRATED march: layer l the segments of 2^l steps.
#pragma once

#include <volfuse/scene.hpp>

#include "gl/objects.hpp"

namespace volfuse::render {

inline constexpr int kPreintegrationSize = 256; // table entries per side (PREINT_SIZE)

struct PreintegrationTexture {
    gl::Texture texture; // RGBA32F, kPreintegrationSize^2 x levels
    int levels = 0;
    double ms = 0.0; // the time building the tables took
};

// Tables of `levels` lengths, step * 2^l, for `volume`'s transfer function.
PreintegrationTexture make_preintegration_texture(const SceneVolume& volume, double step,
                                                  int levels);

} // namespace volfuse::render
