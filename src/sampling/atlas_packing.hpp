// Placing boxes of texels (the bricks of a scene's volumes) in one 3D texture.
//
// Shelf packing: boxes sorted by depth (z), then height (y), go into layers along z as
// deep as their first box; a layer is filled with rows along y as high as their first
// box; a row with boxes along x up to the atlas width. The width and height start at the
// cube root of the boxes' total volume (at least the widest and highest box) and double
// up to the texture limit until the layers fit in its depth.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace volfuse::sampling {

struct AtlasPlacement {
    glm::ivec3 extent{0};            // texels of the atlas per axis, each <= the limit
    std::vector<glm::ivec3> origins; // the first texel of box i, in the order given
};

// nullopt when the boxes do not fit one texture of `max_size` texels per axis. Every box
// must be at least 1 and at most max_size per axis.
std::optional<AtlasPlacement> pack_boxes(const std::vector<glm::ivec3>& sizes, int max_size);

} // namespace volfuse::sampling
