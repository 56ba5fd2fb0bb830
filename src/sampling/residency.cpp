// Bricks and levels under a GPU memory budget (see residency.hpp).
#include "sampling/residency.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <numeric>

#include <volfuse/parallel.hpp>
#include <volfuse/volume.hpp>

#include "sampling/levels.hpp"

namespace volfuse::sampling {

namespace {

std::size_t linear(const glm::ivec3& p, const glm::ivec3& grid) {
    return (std::size_t(p.z) * std::size_t(grid.y) + std::size_t(p.y)) * std::size_t(grid.x) +
           std::size_t(p.x);
}

glm::ivec3 position(std::size_t i, const glm::ivec3& grid) {
    const std::size_t plane = std::size_t(grid.x) * std::size_t(grid.y);
    return {int(i % std::size_t(grid.x)), int(i % plane / std::size_t(grid.x)), int(i / plane)};
}

std::size_t brick_count(const glm::ivec3& grid) {
    return std::size_t(grid.x) * std::size_t(grid.y) * std::size_t(grid.z);
}

glm::ivec3 parent(const ResidencyVolume& v, const glm::ivec3& b, int level) {
    return parent_brick(b, level, v.level_grid[std::size_t(level)]);
}

// Per level, how many level-0 bricks draw from each of its bricks.
using References = std::vector<std::vector<int>>;

} // namespace

glm::ivec3 parent_brick(const glm::ivec3& b, int level, const glm::ivec3& level_grid) {
    return glm::min(b >> level, level_grid - 1);
}

std::optional<Residency> plan_residency(const std::vector<ResidencyVolume>& volumes,
                                        std::int64_t budget) {
    const std::size_t n = volumes.size();
    // The distinct level-l bricks volume i's non-empty bricks need, in bytes.
    auto uniform_bytes = [&](std::size_t i, int level) {
        const ResidencyVolume& v = volumes[i];
        std::vector<std::uint8_t> needed(brick_count(v.level_grid[std::size_t(level)]), 0);
        for (std::size_t b = 0; b < v.empty.size(); ++b)
            if (!v.empty[b])
                needed[linear(parent(v, position(b, v.grid), level),
                              v.level_grid[std::size_t(level)])] = 1;
        return std::int64_t(std::count(needed.begin(), needed.end(), 1)) *
               v.brick_bytes[std::size_t(level)];
    };
    std::vector<int> coarsest(n);
    for (std::size_t i = 0; i < n; ++i)
        coarsest[i] = int(volumes[i].level_grid.size()) - 1;
    const auto uniform = choose_levels(uniform_bytes, coarsest, budget);
    if (!uniform)
        return std::nullopt;

    Residency r;
    std::vector<References> refs(n);
    for (std::size_t i = 0; i < n; ++i) {
        const ResidencyVolume& v = volumes[i];
        for (const glm::ivec3& g : v.level_grid)
            refs[i].emplace_back(brick_count(g), 0);
        r.level.emplace_back(v.empty.size(), kEmptyBrick);
        for (std::size_t b = 0; b < v.empty.size(); ++b) {
            if (v.empty[b])
                continue;
            const int l = (*uniform)[i];
            r.level[i][b] = l;
            int& count = refs[i][std::size_t(l)][linear(parent(v, position(b, v.grid), l),
                                                        v.level_grid[std::size_t(l)])];
            if (count++ == 0)
                r.bytes += v.brick_bytes[std::size_t(l)];
        }
    }

    // Refinement in priority order, each brick as far as the budget lets it.
    std::vector<std::pair<std::size_t, std::size_t>> order; // (volume, brick)
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t b = 0; b < volumes[i].empty.size(); ++b)
            if (!volumes[i].empty[b] && r.level[i][b] > 0)
                order.emplace_back(i, b);
    std::stable_sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
        return volumes[a.first].priority[a.second] < volumes[b.first].priority[b.second];
    });
    for (const auto& [i, b] : order) {
        const ResidencyVolume& v = volumes[i];
        const glm::ivec3 p = position(b, v.grid);
        for (int& l = r.level[i][b]; l > 0;) {
            const std::size_t from = linear(parent(v, p, l), v.level_grid[std::size_t(l)]);
            const std::size_t to = linear(parent(v, p, l - 1), v.level_grid[std::size_t(l - 1)]);
            int& from_count = refs[i][std::size_t(l)][from];
            int& to_count = refs[i][std::size_t(l - 1)][to];
            const std::int64_t bytes = r.bytes +
                                       (to_count == 0 ? v.brick_bytes[std::size_t(l - 1)] : 0) -
                                       (from_count == 1 ? v.brick_bytes[std::size_t(l)] : 0);
            if (bytes > budget)
                break;
            r.bytes = bytes;
            --from_count;
            ++to_count;
            --l;
        }
    }
    return r;
}

std::vector<glm::vec2> brick_value_ranges(const Volume& volume, const BrickLayout& layout,
                                          const Progress& progress) {
    std::vector<glm::vec2> ranges(std::size_t(layout.brick_count()));
    const glm::ivec3 n = volume.dims;
    const std::size_t nx = std::size_t(n.x), nxy = nx * std::size_t(n.y);
    std::atomic<std::int64_t> next{0};
    volume.values.visit([&](auto voxels) {
        run_on_threads(worker_count(0, ranges.size()), [&](unsigned thread) {
            for (std::int64_t b; (b = next++) < layout.brick_count();) {
                const glm::ivec3 p = layout.position(b);
                const glm::ivec3 lo = glm::max(p * layout.core - 1, glm::ivec3(0));
                const glm::ivec3 hi = glm::min((p + 1) * layout.core, n - 1);
                float min = std::numeric_limits<float>::max();
                float max = std::numeric_limits<float>::lowest();
                for (int k = lo.z; k <= hi.z; ++k)
                    for (int j = lo.y; j <= hi.y; ++j) {
                        const auto* row =
                            voxels.data() + std::size_t(k) * nxy + std::size_t(j) * nx;
                        for (int i = lo.x; i <= hi.x; ++i) {
                            min = std::min(min, float(row[i]));
                            max = std::max(max, float(row[i]));
                        }
                    }
                ranges[std::size_t(b)] = {min, max};
                if (thread == 0 && progress)
                    progress(double(b + 1) / double(layout.brick_count()));
            }
        });
    });
    return ranges;
}

} // namespace volfuse::sampling
