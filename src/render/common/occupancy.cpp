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
    // Index-space position of a brick grid point, clamped to the volume box.
    auto grid_point = [&](glm::ivec3 g) {
        return glm::min(glm::dvec3(g * kBrickSize), glm::dvec3(dims)) - 0.5;
    };
    // Per axis and side, per slice of bricks, the faces to emit form a 2D mask over the other
    // two axes (u, w), merged greedily into rectangles: far fewer triangles to rasterize.
    // Merged rectangles meet in T-junctions, where rasterization may leave a pixel between
    // them uncovered; each rectangle therefore grows by kOverlap voxels within its plane. The
    // grown strips lie just outside occupied bricks, which can only widen a ray's bounds.
    constexpr double kOverlap = 0.01;
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        const int nu = occ.bricks[u], nw = occ.bricks[w];
        std::vector<std::uint8_t> mask(std::size_t(nu) * std::size_t(nw));
        auto cell = [&](int i, int j) -> std::uint8_t& { return mask[std::size_t(j) * nu + i]; };
        for (int side = 0; side < 2; ++side)
            for (int slice = 0; slice < occ.bricks[axis]; ++slice) {
                for (int j = 0; j < nw; ++j)
                    for (int i = 0; i < nu; ++i) {
                        glm::ivec3 b(0);
                        b[axis] = slice;
                        b[u] = i;
                        b[w] = j;
                        glm::ivec3 n = b;
                        n[axis] += side ? 1 : -1;
                        cell(i, j) = occupied(b) && !occupied(n);
                    }
                for (int j = 0; j < nw; ++j)
                    for (int i = 0; i < nu; ++i) {
                        if (!cell(i, j))
                            continue;
                        int width = 1, height = 1;
                        while (i + width < nu && cell(i + width, j))
                            ++width;
                        auto row_full = [&](int row) {
                            for (int x = i; x < i + width; ++x)
                                if (!cell(x, row))
                                    return false;
                            return true;
                        };
                        while (j + height < nw && row_full(j + height))
                            ++height;
                        for (int y = j; y < j + height; ++y)
                            for (int x = i; x < i + width; ++x)
                                cell(x, y) = 0;
                        // The rectangle lies on grid plane slice + side.
                        glm::ivec3 g0(0);
                        g0[axis] = slice + side;
                        g0[u] = i;
                        g0[w] = j;
                        glm::ivec3 g1 = g0;
                        g1[u] += width;
                        g1[w] += height;
                        glm::dvec3 lo = grid_point(g0), hi = grid_point(g1);
                        lo[u] -= kOverlap;
                        lo[w] -= kOverlap;
                        hi[u] += kOverlap;
                        hi[w] += kOverlap;
                        glm::dvec3 c[4] = {lo, lo, hi, hi};
                        c[1][u] = hi[u];
                        c[3][u] = lo[u];
                        glm::vec3 p[4];
                        for (int k = 0; k < 4; ++k)
                            p[k] = glm::vec3(m * glm::dvec4(c[k], 1.0));
                        triangles.insert(triangles.end(), {p[0], p[1], p[2], p[0], p[2], p[3]});
                    }
            }
    }
}

} // namespace volfuse::render
