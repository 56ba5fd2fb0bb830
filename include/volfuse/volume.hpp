// A scalar volume on a regular grid, in memory, with its orientation.
//
// Voxel centres sit at integer index (i, j, k), i = 0..dims.x-1 and so on; the
// volume's box spans index [-0.5, dims - 0.5] on each axis (texture coordinate
// (i + 0.5) / n). `world_from_index` maps index space to the file's world frame
// (patient RAS for medical files, see DESIGN.md §1); a scene may place the
// volume further with its own transform (SceneVolume::transform).
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>

#include <volfuse/progress.hpp>
#include <volfuse/voxel_data.hpp>

namespace volfuse {

// An axis-aligned box in some space, lo <= hi componentwise when not empty.
struct Box3 {
    glm::dvec3 lo{0.0};
    glm::dvec3 hi{0.0};
};

struct Volume {
    glm::ivec3 dims{0};                     // voxels along i, j, k (all >= 1)
    VoxelType source_type = VoxelType::F32; // the type in the file (values may be converted)
    VoxelData values;                       // i fastest, then j, then k; size = voxel_count()
    glm::dmat4 world_from_index{1.0};       // file orientation, columns = axis steps + origin
    float min_value = 0.0f;                 // value range of `values`, set by compute_range()
    float max_value = 0.0f;
    std::string source; // where it came from (file path or "procedural:...")

    std::size_t voxel_count() const {
        return std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z);
    }
    float at(int i, int j, int k) const {
        return values[(std::size_t(k) * std::size_t(dims.y) + std::size_t(j)) *
                          std::size_t(dims.x) +
                      std::size_t(i)];
    }
    // Length of each index axis in world units (the columns of world_from_index).
    glm::dvec3 spacing() const;
    // Sets min_value and max_value from the finite `values`, reporting progress from 0 to 1
    // for big volumes; returns the index of the first value that is not finite (NaN or
    // infinity), or voxel_count() when all are.
    std::size_t compute_range(const Progress& progress = {});
};

// Trilinear interpolation at a point in index space, clamped to the edge voxel
// (DESIGN.md §1, Reconstruction). Callers test the box themselves.
double sample_trilinear(const Volume& volume, const glm::dvec3& index_pos);

// The box average of blocks of f = min(factor, n) voxels per axis (n the axis length):
// dims floor(n / f) (remainder voxels at the high end dropped). New index j lies at old
// index f * j + (f - 1) / 2, so world_from_index becomes
// old * translate((f - 1) / 2) * scale(f). factor >= 1; the source becomes "SOURCE/N".
// The values keep their type: integer averages are rounded half up (floor(mean + 1/2)),
// which keeps the source's precision at an eighth of the memory a level of floats takes.
// Runs on every hardware thread, reporting progress for big volumes.
Volume downsample(const Volume& volume, int factor, const Progress& progress = {});

// The world-space axis-aligned bounds of the box [-0.5, dims - 0.5] under `world_from_index`.
Box3 world_bounds(const glm::dmat4& world_from_index, const glm::ivec3& dims);

} // namespace volfuse
