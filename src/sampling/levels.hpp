// Which level of its pyramid each volume is drawn from under a GPU memory budget (DESIGN.md
// §1, "Bricks and levels": level l is the volume box-averaged over blocks of 2^l voxels).
#pragma once

#include <cstdint>
#include <functional>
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

// The number of levels below level 0 a volume of `dims` voxels has: halving every axis
// longer than one voxel until none is (downsample() keeps an axis of 1 at 1).
int coarsest_level(int dims_x, int dims_y, int dims_z);

} // namespace volfuse::sampling
