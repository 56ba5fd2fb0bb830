// Template definitions of brick_layout.hpp.
#pragma once

#include <algorithm>
#include <cstddef>

#include <volfuse/volume.hpp>

namespace volfuse::sampling {

template <class Write>
void for_each_brick_voxel(const BrickLayout& layout, const glm::ivec3& b, Write&& write) {
    const glm::ivec3 first = layout.first_voxel(b);
    const glm::ivec3 size = layout.stored();
    const glm::ivec3 last = layout.dims - 1;
    std::size_t texel = 0;
    for (int z = 0; z < size.z; ++z) {
        const int k = std::clamp(first.z + z, 0, last.z);
        for (int y = 0; y < size.y; ++y) {
            const int j = std::clamp(first.y + y, 0, last.y);
            for (int x = 0; x < size.x; ++x)
                write(texel++, std::clamp(first.x + x, 0, last.x), j, k);
        }
    }
}

template <class Write>
void for_each_brick_texel(const Volume& volume, const BrickLayout& layout, const glm::ivec3& b,
                          Write&& write) {
    const std::size_t nx = std::size_t(volume.dims.x), nxy = nx * std::size_t(volume.dims.y);
    volume.values.visit([&](auto voxels) {
        for_each_brick_voxel(layout, b, [&](std::size_t texel, int i, int j, int k) {
            write(texel, voxels[std::size_t(k) * nxy + std::size_t(j) * nx + std::size_t(i)]);
        });
    });
}

} // namespace volfuse::sampling
