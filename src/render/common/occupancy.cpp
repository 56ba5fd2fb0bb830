// Brick occupancy and its boundary faces (see occupancy.hpp).
#include "occupancy.hpp"

#include <algorithm>

namespace volfuse::render {

BrickOccupancy compute_occupancy(const SceneVolume& sv) {
    const Volume& v = *sv.volume;
    BrickOccupancy occ;
    occ.bricks = (v.dims + kBrickSize - 1) / kBrickSize;
    occ.occupied.assign(std::size_t(occ.bricks.x) * occ.bricks.y * occ.bricks.z, 0);

    // Min and max per brick over its voxels and a one-voxel apron, in two separable passes
    // would be faster; a direct loop over each brick's (B+2)^3 voxels costs ~1.4x the volume.
    for (int bz = 0; bz < occ.bricks.z; ++bz)
        for (int by = 0; by < occ.bricks.y; ++by)
            for (int bx = 0; bx < occ.bricks.x; ++bx) {
                const glm::ivec3 b(bx, by, bz);
                const glm::ivec3 lo = glm::max(b * kBrickSize - 1, glm::ivec3(0));
                const glm::ivec3 hi = glm::min((b + 1) * kBrickSize, v.dims - 1);
                float mn = v.at(lo.x, lo.y, lo.z), mx = mn;
                for (int k = lo.z; k <= hi.z; ++k)
                    for (int j = lo.y; j <= hi.y; ++j)
                        for (int i = lo.x; i <= hi.x; ++i) {
                            const float x = v.at(i, j, k);
                            mn = std::min(mn, x);
                            mx = std::max(mx, x);
                        }
                // normalize() is monotone, so the s-range is the image of [mn, mx].
                const double s0 = sv.normalize(mn), s1 = sv.normalize(mx);
                if (sv.tf.max_sigma(s0, s1) > 0.0) {
                    occ.occupied[(std::size_t(bz) * occ.bricks.y + by) * occ.bricks.x + bx] = 1;
                    ++occ.occupied_count;
                }
            }
    return occ;
}

std::vector<std::uint8_t> fill_cavities(const BrickOccupancy& occ) {
    const glm::ivec3 n = occ.bricks;
    auto index = [&](glm::ivec3 b) {
        return (std::size_t(b.z) * std::size_t(n.y) + std::size_t(b.y)) * std::size_t(n.x) +
               std::size_t(b.x);
    };
    // Flood the empty bricks reachable from outside the grid (6-connected); every brick left
    // unreached is occupied or a cavity.
    std::vector<std::uint8_t> outside(occ.occupied.size(), 0);
    std::vector<glm::ivec3> stack;
    auto visit = [&](glm::ivec3 b) {
        const std::size_t i = index(b);
        if (!occ.occupied[i] && !outside[i]) {
            outside[i] = 1;
            stack.push_back(b);
        }
    };
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x)
                if (x == 0 || y == 0 || z == 0 || x == n.x - 1 || y == n.y - 1 || z == n.z - 1)
                    visit({x, y, z});
    while (!stack.empty()) {
        const glm::ivec3 b = stack.back();
        stack.pop_back();
        for (int axis = 0; axis < 3; ++axis)
            for (int side = -1; side <= 1; side += 2) {
                glm::ivec3 nb = b;
                nb[axis] += side;
                if (nb[axis] >= 0 && nb[axis] < n[axis])
                    visit(nb);
            }
    }
    std::vector<std::uint8_t> solid(outside.size());
    for (std::size_t i = 0; i < solid.size(); ++i)
        solid[i] = !outside[i];
    return solid;
}

void append_occupancy_boundary(const SceneVolume& sv, const BrickOccupancy& occ,
                               std::vector<glm::vec3>& triangles) {
    const glm::dmat4 m = sv.world_from_index();
    const glm::ivec3 dims = sv.volume->dims;
    const std::vector<std::uint8_t> solid = fill_cavities(occ);
    auto occupied = [&](glm::ivec3 b) {
        return glm::all(glm::greaterThanEqual(b, glm::ivec3(0))) &&
               glm::all(glm::lessThan(b, occ.bricks)) &&
               solid[(std::size_t(b.z) * occ.bricks.y + std::size_t(b.y)) * occ.bricks.x +
                     std::size_t(b.x)];
    };
    // Index-space corner of a brick grid point, clamped to the volume box.
    auto corner = [&](glm::ivec3 g) {
        const glm::dvec3 idx = glm::min(glm::dvec3(g * kBrickSize), glm::dvec3(dims)) - 0.5;
        return glm::vec3(m * glm::dvec4(idx, 1.0));
    };
    for (int bz = 0; bz < occ.bricks.z; ++bz)
        for (int by = 0; by < occ.bricks.y; ++by)
            for (int bx = 0; bx < occ.bricks.x; ++bx) {
                const glm::ivec3 b(bx, by, bz);
                if (!occupied(b))
                    continue;
                for (int axis = 0; axis < 3; ++axis)
                    for (int side = 0; side < 2; ++side) {
                        glm::ivec3 n = b;
                        n[axis] += side ? 1 : -1;
                        if (occupied(n))
                            continue;
                        // The face lies on grid plane b[axis] + side, spanning the other two axes.
                        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
                        glm::ivec3 g = b;
                        g[axis] += side;
                        glm::ivec3 g1 = g, g2 = g, g3 = g;
                        g1[u] += 1;
                        g2[u] += 1;
                        g2[w] += 1;
                        g3[w] += 1;
                        const glm::vec3 p0 = corner(g), p1 = corner(g1), p2 = corner(g2),
                                        p3 = corner(g3);
                        triangles.insert(triangles.end(), {p0, p1, p2, p0, p2, p3});
                    }
            }
}

} // namespace volfuse::render
