// Empty-space skipping geometry: which bricks of a volume can give any extinction
// under its window and transfer function, and the boundary faces of those bricks.
//
// A brick is a block of cell^3 voxels (kBrickSize, doubled for volumes of more than
// kMaxCellsPerAxis * kBrickSize voxels along an axis); its region is the part of the volume box
// [-0.5, dims - 0.5] (index space) its voxels own. It is occupied when the TF's largest
// extinction over the s-range of the voxels a trilinear sample inside the region can
// touch (the brick plus a one-voxel apron) is above zero. Every sample position outside
// all occupied regions therefore has zero extinction, so a ray may start at its first
// occupied face and stop at its last without changing the image. Plain C++, no GL.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include <volfuse/progress.hpp>
#include <volfuse/scene.hpp>

namespace volfuse::render {

inline constexpr int kBrickSize = 4;
inline constexpr int kMaxCellsPerAxis = 256;

struct BrickOccupancy {
    int cell = kBrickSize;              // voxels per brick edge
    glm::ivec3 bricks{0};               // bricks along each axis
    std::vector<std::uint8_t> occupied; // 1 when occupied, x fastest
    std::size_t occupied_count = 0;

    bool at(int x, int y, int z) const {
        return occupied[(std::size_t(z) * bricks.y + std::size_t(y)) * bricks.x + std::size_t(x)] !=
               0;
    }
};

// `progress` (called from the calling thread) may be empty.
BrickOccupancy compute_occupancy(const SceneVolume& volume, const Progress& progress = {});

// The occupied bricks with every cavity filled: 1 for bricks that are occupied or not
// reachable from outside the grid through empty bricks (6-connected), x fastest.
std::vector<std::uint8_t> fill_cavities(const BrickOccupancy& occupancy);

// Triangles (3 world-space vertices each) of the outer boundary of the occupied bricks with
// their cavities filled, in world space (SceneVolume::world_from_index()). A ray from
// outside meets its first and last occupied brick on this surface, so the cavity faces,
// which could never be first or last, are left out. Appends to `triangles`.
void append_occupancy_boundary(const SceneVolume& volume, const BrickOccupancy& occupancy,
                               std::vector<glm::vec3>& triangles);

} // namespace volfuse::render
