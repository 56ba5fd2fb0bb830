// Pyramid levels under a budget (see levels.hpp).
#include "sampling/levels.hpp"

#include <algorithm>

namespace volfuse::sampling {

std::optional<std::vector<int>>
choose_levels(const std::function<std::int64_t(std::size_t, int)>& bytes,
              const std::vector<int>& coarsest, std::int64_t budget) {
    const std::size_t n = coarsest.size();
    std::vector<int> levels(n, 0);
    std::vector<std::int64_t> taken(n);
    std::int64_t total = 0;
    for (std::size_t i = 0; i < n; ++i)
        total += taken[i] = bytes(i, 0);
    while (total > budget) {
        std::size_t largest = n;
        for (std::size_t i = 0; i < n; ++i)
            if (levels[i] < coarsest[i] && (largest == n || taken[i] > taken[largest]))
                largest = i;
        if (largest == n)
            return std::nullopt;
        total -= taken[largest];
        total += taken[largest] = bytes(largest, ++levels[largest]);
    }
    return levels;
}

int coarsest_level(int dims_x, int dims_y, int dims_z) {
    int level = 0;
    for (int d = std::max({dims_x, dims_y, dims_z}); d > 1; d /= 2)
        ++level;
    return level;
}

} // namespace volfuse::sampling
