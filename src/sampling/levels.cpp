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

std::vector<glm::ivec3> pyramid_dims(glm::ivec3 dims) {
    std::vector<glm::ivec3> levels{dims};
    while (glm::any(glm::greaterThan(dims, glm::ivec3(1)))) {
        dims = glm::max(dims / 2, glm::ivec3(1));
        levels.push_back(dims);
    }
    return levels;
}

} // namespace volfuse::sampling
