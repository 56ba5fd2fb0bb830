// Which bricks of a scene's volumes are resident on the GPU, and at which pyramid level,
// under a memory budget (DESIGN.md §1, "Bricks and levels").
//
// Levels share the brick grid's core size: brick B of level l covers level-0 bricks
// [B * 2^l, (B + 1) * 2^l) per axis (the last brick of an axis the rest), so a level-0
// brick b draws from level-l brick min(b >> l, grid_l - 1), whose core and apron hold
// every texel a sample or a central difference in b's region reads at that level. A
// level-0 brick that no sample inside it can see (every value its trilinear samples can
// take, its core with a voxel of apron each side, has zero extinction under the transfer
// function) needs no texels at all: it is empty.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include <volfuse/progress.hpp>

#include "sampling/brick_layout.hpp"

namespace volfuse::sampling {

inline constexpr int kEmptyBrick = -1;

struct ResidencyVolume {
    glm::ivec3 grid{0};                    // level-0 bricks per axis
    std::vector<glm::ivec3> level_grid;    // per level 0 .. coarsest: its bricks per axis
    std::vector<std::int64_t> brick_bytes; // per level: GPU bytes of one of its bricks
    std::vector<std::uint8_t> empty;       // per level-0 brick (x fastest): 1 when empty
    std::vector<double> priority;          // per level-0 brick: lower refines first
};

// The brick of level `level` (of `level_grid` bricks per axis) level-0 brick b draws from.
glm::ivec3 parent_brick(const glm::ivec3& b, int level, const glm::ivec3& level_grid);

struct Residency {
    std::vector<std::vector<int>> level; // per volume, per level-0 brick: level or kEmptyBrick
    std::int64_t bytes = 0;              // of the resident bricks
};

// The finest levels that fit `budget`: first one level per volume for all its non-empty
// bricks (choose_levels: the volume taking the most bytes goes one level coarser until all
// fit), then, in order of priority over every volume's non-empty bricks, each brick made
// finer level by level while the bricks it then needs fit (a coarser brick is freed once no
// brick draws from it). nullopt when even the coarsest levels do not fit.
std::optional<Residency> plan_residency(const std::vector<ResidencyVolume>& volumes,
                                        std::int64_t budget);

// Per brick of `layout` (x fastest), the (min, max) of `volume`'s values over the voxels its
// samples and their central differences read: the core and one voxel each side, clamped.
// `progress` (called from the calling thread) may be empty.
std::vector<glm::vec2> brick_value_ranges(const Volume& volume, const BrickLayout& layout,
                                          const Progress& progress = {});

} // namespace volfuse::sampling
