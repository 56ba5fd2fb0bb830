// How a volume is cut into bricks for the GPU (DESIGN.md §1, "Bricks and levels").
//
// A brick holds `core` voxels per axis of the volume, [b * core, (b + 1) * core) along
// each axis for brick b (the last brick of an axis may hold fewer), and stores an apron
// around them: kApronLow voxels below and kApronHigh above, replicated from the edge voxel
// where they fall outside the volume. The apron is what the renderers' sampling reads
// beyond the core: trilinear filtering anywhere in the core needs voxels up to core (one
// above), and central differences one voxel further each way, so a sample and its gradient
// come from the one brick whose core holds the sample, and bricks meet without seams.
// Every brick of a layout stores the same `stored()` texels per axis.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>

namespace volfuse {
struct Volume;
}

namespace volfuse::sampling {

inline constexpr int kApronLow = 1;
inline constexpr int kApronHigh = 2;
// Core voxels per edge of the bricks of a volume too large for one 3D texture when the
// scene asks for no brick size (bench/README.md, "Brick size", has the measurement).
inline constexpr int kDefaultBrickSize = 125;

struct BrickLayout {
    glm::ivec3 dims{0}; // the volume's voxels per axis
    glm::ivec3 core{0}; // core voxels per brick per axis (dims when the volume is one brick)
    glm::ivec3 grid{0}; // bricks per axis

    glm::ivec3 stored() const { return core + kApronLow + kApronHigh; }
    std::int64_t brick_count() const { return std::int64_t(grid.x) * grid.y * grid.z; }
    bool whole() const { return brick_count() == 1; }
    // Brick b's linear index (x fastest) and its grid position.
    std::int64_t index(const glm::ivec3& b) const {
        return (std::int64_t(b.z) * grid.y + b.y) * grid.x + b.x;
    }
    glm::ivec3 position(std::int64_t index) const;
    // The volume index of the first texel brick b stores (b * core - kApronLow).
    glm::ivec3 first_voxel(const glm::ivec3& b) const { return b * core - kApronLow; }
};

// The layout for a volume of `dims` voxels. brick_size 0 (auto): the volume is one brick
// when its stored size fits `max_texture_size` on every axis, else bricks of
// kDefaultBrickSize; brick_size > 0: bricks of that many core voxels (fewer on an axis
// shorter than that). The stored size never exceeds max_texture_size: an asked size that
// would is reduced to fit. Requires dims >= 1, max_texture_size > kApronLow + kApronHigh.
BrickLayout make_brick_layout(const glm::ivec3& dims, int brick_size, int max_texture_size);

// Brick b's stored texels, x fastest, the apron replicated from the volume's edge voxels:
// calls write(texel_index, voxel_value) for each of the stored().x * y * z texels.
template <class Write>
void for_each_brick_texel(const Volume& volume, const BrickLayout& layout, const glm::ivec3& b,
                          Write&& write);

// The same with the voxel's index instead of its value: write(texel_index, i, j, k), the
// index clamped to the volume.
template <class Write>
void for_each_brick_voxel(const BrickLayout& layout, const glm::ivec3& b, Write&& write);

} // namespace volfuse::sampling

#include "sampling/brick_layout_impl.hpp"
