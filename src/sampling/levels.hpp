// Which level of its pyramid each volume is drawn from under a GPU memory budget (DESIGN.md
// §1, "Bricks and levels": level l is the volume box-averaged over blocks of 2^l voxels).
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace volfuse::sampling {

// bytes(i, l): the GPU bytes volume i takes at level l, not increasing with l;
// coarsest[i]: its last level. Starting from level 0 for every volume, the volume taking
// the most bytes goes one level coarser until the total fits `budget`. nullopt when even
// the coarsest levels do not fit.
std::optional<std::vector<int>>
choose_levels(const std::function<std::int64_t(std::size_t, int)>& bytes,
              const std::vector<int>& coarsest, std::int64_t budget);

// The voxels per axis of every level of a volume of `dims` voxels, level 0 first: halving
// every axis longer than one voxel (rounding down, as downsample() does; an axis of 1 stays
// 1) until none is.
std::vector<glm::ivec3> pyramid_dims(glm::ivec3 dims);

} // namespace volfuse::sampling
