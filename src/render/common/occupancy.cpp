// Brick occupancy and its boundary faces (see occupancy.hpp).
#include "occupancy.hpp"

#include <algorithm>
#include <atomic>
#include <limits>

#include <volfuse/parallel.hpp>

namespace volfuse::render {

namespace {

// The cell edge for `dims`: kBrickSize voxels, doubled until no axis has more than
// kMaxCellsPerAxis cells (finer grids cost more in the flood fill and the boundary than
// they skip).
int cell_size(const glm::ivec3& dims) {
    int cell = kBrickSize;
    while ((std::max({dims.x, dims.y, dims.z}) + cell - 1) / cell > kMaxCellsPerAxis)
        cell *= 2;
    return cell;
}

// The voxels [lo, hi] a trilinear sample in cell c (of `cell` voxels) along an axis of n
// voxels can touch: the cell and a one-voxel apron each side, clamped.
glm::ivec2 cell_window(int c, int cell, int n) {
    return {std::max(c * cell - 1, 0), std::min((c + 1) * cell, n - 1)};
}

} // namespace

BrickOccupancy compute_occupancy(const SceneVolume& sv, const Progress& progress) {
    const Volume& v = *sv.volume;
    BrickOccupancy occ;
    occ.cell = cell_size(v.dims);
    occ.bricks = (v.dims + occ.cell - 1) / occ.cell;
    const glm::ivec3 n = v.dims, g = occ.bricks;
    occ.occupied.assign(std::size_t(g.x) * std::size_t(g.y) * std::size_t(g.z), 0);
    const std::size_t nx = std::size_t(n.x), nxy = nx * std::size_t(n.y);

    // Per slab of cells along z, separably: the min and max over each cell's x window for
    // every row of the slab's z window, then over the y windows, then over z; memory for one
    // slab only. Slabs are taken by the threads in turn.
    std::atomic<int> next{0};
    v.values.visit([&](auto voxels) {
        run_on_threads(worker_count(0, std::size_t(g.z)), [&](unsigned thread) {
            std::vector<glm::vec2> rows, columns;
            for (int cz; (cz = next++) < g.z;) {
                const glm::ivec2 wz = cell_window(cz, occ.cell, n.z);
                const int depth = wz.y - wz.x + 1;
                rows.assign(std::size_t(depth) * std::size_t(n.y) * std::size_t(g.x), {});
                for (int z = 0; z < depth; ++z)
                    for (int y = 0; y < n.y; ++y) {
                        const auto* row =
                            voxels.data() + std::size_t(wz.x + z) * nxy + std::size_t(y) * nx;
                        for (int cx = 0; cx < g.x; ++cx) {
                            const glm::ivec2 wx = cell_window(cx, occ.cell, n.x);
                            float lo = float(row[wx.x]), hi = lo;
                            for (int x = wx.x + 1; x <= wx.y; ++x) {
                                lo = std::min(lo, float(row[x]));
                                hi = std::max(hi, float(row[x]));
                            }
                            rows[(std::size_t(z) * n.y + std::size_t(y)) * g.x + std::size_t(cx)] =
                                {lo, hi};
                        }
                    }
                columns.assign(
                    std::size_t(g.y) * std::size_t(g.x),
                    {std::numeric_limits<float>::max(), std::numeric_limits<float>::lowest()});
                for (int z = 0; z < depth; ++z)
                    for (int cy = 0; cy < g.y; ++cy) {
                        const glm::ivec2 wy = cell_window(cy, occ.cell, n.y);
                        for (int y = wy.x; y <= wy.y; ++y)
                            for (int cx = 0; cx < g.x; ++cx) {
                                const glm::vec2 r =
                                    rows[(std::size_t(z) * n.y + std::size_t(y)) * g.x +
                                         std::size_t(cx)];
                                glm::vec2& c = columns[std::size_t(cy) * g.x + std::size_t(cx)];
                                c = {std::min(c.x, r.x), std::max(c.y, r.y)};
                            }
                    }
                for (std::size_t i = 0; i < columns.size(); ++i)
                    // normalize() is monotone, so the s-range is the image of [min, max].
                    occ.occupied[std::size_t(cz) * columns.size() + i] = sv.tf.any_extinction(
                        sv.normalize(columns[i].x), sv.normalize(columns[i].y));
                if (thread == 0 && progress)
                    progress(double(cz + 1) / double(g.z));
            }
        });
    });
    occ.occupied_count = std::size_t(std::count(occ.occupied.begin(), occ.occupied.end(), 1));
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
        return glm::min(glm::dvec3(g * occ.cell), glm::dvec3(dims)) - 0.5;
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
