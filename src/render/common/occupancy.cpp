// Brick occupancy and its boundary faces (see occupancy.hpp).
#include "occupancy.hpp"

#include <algorithm>

namespace volfuse::render {

namespace {

std::size_t offset(glm::ivec3 p, glm::ivec3 n) { // x fastest
    return (std::size_t(p.z) * std::size_t(n.y) + std::size_t(p.y)) * std::size_t(n.x) +
           std::size_t(p.x);
}

// A voxel value as a (min, max) range, and a range as itself.
glm::vec2 range_of(float x) {
    return {x, x};
}
glm::vec2 range_of(glm::vec2 r) {
    return r;
}

// Min and max of `in` over each brick's window along one axis: `in` has n[axis] entries
// along it, the output one per brick, over the brick's voxels and a one-voxel apron each
// side (clamped to the grid), as (min, max) pairs. `n` is the shape of `in` (x fastest);
// the output has the same shape with n[axis] replaced by the brick count.
template <typename T>
std::vector<glm::vec2> brick_window(const std::vector<T>& in, glm::ivec3 n, int axis, int bricks) {
    glm::ivec3 m = n;
    m[axis] = bricks;
    const std::size_t step = axis == 0 ? 1 : axis == 1 ? std::size_t(n.x) : std::size_t(n.x) * n.y;
    std::vector<glm::vec2> out(std::size_t(m.x) * std::size_t(m.y) * std::size_t(m.z));
    glm::ivec3 p(0);
    for (p.z = 0; p.z < m.z; ++p.z)
        for (p.y = 0; p.y < m.y; ++p.y)
            for (p.x = 0; p.x < m.x; ++p.x) {
                const int b = p[axis];
                const int lo = std::max(b * kBrickSize - 1, 0);
                const int hi = std::min((b + 1) * kBrickSize, n[axis] - 1);
                glm::ivec3 q = p;
                q[axis] = lo;
                std::size_t i = offset(q, n);
                glm::vec2 r = range_of(in[i]);
                for (int c = lo + 1; c <= hi; ++c) {
                    i += step;
                    const glm::vec2 e = range_of(in[i]);
                    r = {std::min(r.x, e.x), std::max(r.y, e.y)};
                }
                out[offset(p, m)] = r;
            }
    return out;
}

} // namespace

BrickOccupancy compute_occupancy(const SceneVolume& sv) {
    const Volume& v = *sv.volume;
    BrickOccupancy occ;
    occ.bricks = (v.dims + kBrickSize - 1) / kBrickSize;

    // Min and max per brick over its voxels and a one-voxel apron, in three separable
    // passes (x, then y, then z), each on the previous pass's smaller grid.
    std::vector<glm::vec2> range = brick_window(v.values, v.dims, 0, occ.bricks.x);
    glm::ivec3 n(occ.bricks.x, v.dims.y, v.dims.z);
    for (int axis = 1; axis < 3; ++axis) {
        range = brick_window(range, n, axis, occ.bricks[axis]);
        n[axis] = occ.bricks[axis];
    }
    occ.occupied.assign(range.size(), 0);
    for (std::size_t i = 0; i < range.size(); ++i) {
        // normalize() is monotone, so the s-range is the image of [min, max].
        if (sv.tf.any_extinction(sv.normalize(range[i].x), sv.normalize(range[i].y))) {
            occ.occupied[i] = 1;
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
    // them uncovered (a crack up to one subpixel step of the rasteriser wide: 1/256 pixel on
    // llvmpipe); each rectangle therefore grows by kOverlap voxels within its plane, enough
    // wherever a voxel spans more than 1/128 pixel (0.01 voxels left four pixels of
    // brick_gltest's 256x256x2100 TallVolume, a voxel about 0.2 pixels wide, unmarched). The
    // grown strips lie just outside occupied bricks, which can only widen a ray's bounds.
    constexpr double kOverlap = 0.5;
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
