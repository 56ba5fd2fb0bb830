// Which bricks are resident at which level under a budget: empty bricks take nothing, a
// budget between two levels leaves the highest-priority bricks finer, coarse bricks are
// freed when no brick draws from them, and a budget below the coarsest level fails. Also
// the value ranges that decide emptiness.
#include <gtest/gtest.h>

#include <volfuse/volume.hpp>

#include "sampling/residency.hpp"

namespace volfuse::sampling {
namespace {

// A volume of 4x4x4 level-0 bricks: level 1 has 2x2x2, level 2 one brick. Bytes per brick
// 100 at every level (the same stored size); priority: the brick's x (low x first).
ResidencyVolume cube(std::vector<std::uint8_t> empty = {}) {
    ResidencyVolume v;
    v.grid = {4, 4, 4};
    v.level_grid = {{4, 4, 4}, {2, 2, 2}, {1, 1, 1}};
    v.brick_bytes = {100, 100, 100};
    v.empty = empty.empty() ? std::vector<std::uint8_t>(64, 0) : std::move(empty);
    for (int b = 0; b < 64; ++b)
        v.priority.push_back(double(b % 4));
    return v;
}

int count(const std::vector<int>& levels, int level) {
    return int(std::count(levels.begin(), levels.end(), level));
}

TEST(Residency, EverythingFitsAtLevelZero) {
    const auto r = plan_residency({cube()}, 6400);
    ASSERT_TRUE(r);
    EXPECT_EQ(count(r->level[0], 0), 64);
    EXPECT_EQ(r->bytes, 6400);
}

TEST(Residency, EmptyBricksTakeNothing) {
    std::vector<std::uint8_t> empty(64, 1);
    empty[0] = empty[63] = 0; // two corners hold something
    const auto r = plan_residency({cube(empty)}, 200);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->level[0][0], 0);
    EXPECT_EQ(r->level[0][63], 0);
    EXPECT_EQ(count(r->level[0], kEmptyBrick), 62);
    EXPECT_EQ(r->bytes, 200);
}

TEST(Residency, BudgetBetweenLevelsRefinesByPriority) {
    // Level 1 (8 bricks, 800 bytes) fits 1000; what is left refines the low-x bricks: a
    // level-1 brick is freed once its 8 level-0 bricks are all finer.
    const auto r = plan_residency({cube()}, 1000);
    ASSERT_TRUE(r);
    EXPECT_LE(r->bytes, 1000);
    const int fine = count(r->level[0], 0);
    EXPECT_GT(fine, 0);
    EXPECT_EQ(fine + count(r->level[0], 1), 64);
    for (int b = 0; b < 64; ++b) { // every fine brick has priority at most any coarse one's
        if (r->level[0][std::size_t(b)] != 0)
            continue;
        for (int c = 0; c < 64; ++c) {
            if (r->level[0][std::size_t(c)] == 1) {
                EXPECT_LE(b % 4, c % 4);
            }
        }
    }
    // The bytes are the distinct bricks drawn from.
    std::vector<int> coarse(8, 0);
    int level0 = 0;
    for (int b = 0; b < 64; ++b) {
        const glm::ivec3 p(b % 4, b / 4 % 4, b / 16);
        if (r->level[0][std::size_t(b)] == 1) {
            const glm::ivec3 q = parent_brick(p, 1, {2, 2, 2});
            coarse[std::size_t(q.x + 2 * q.y + 4 * q.z)] = 1;
        } else {
            ++level0;
        }
    }
    EXPECT_EQ(r->bytes, 100 * (level0 + std::count(coarse.begin(), coarse.end(), 1)));
}

TEST(Residency, TheLargestVolumeGoesCoarserFirst) {
    ResidencyVolume small = cube();
    small.brick_bytes = {10, 10, 10};
    const auto r = plan_residency({cube(), small}, 900 + 640);
    ASSERT_TRUE(r);
    EXPECT_EQ(count(r->level[1], 0), 64); // the small volume stays at full resolution
    EXPECT_LE(r->bytes, 1540);
}

TEST(Residency, BelowTheCoarsestLevelFails) {
    EXPECT_FALSE(plan_residency({cube()}, 99));
    EXPECT_TRUE(plan_residency({cube()}, 100));
}

TEST(Residency, ParentBricksClampToTheLevelsGrid) {
    // 5 level-0 bricks along x, level 1 has 2 (5 / 2 voxels' worth rounded down).
    EXPECT_EQ(parent_brick({4, 0, 0}, 1, {2, 1, 1}), glm::ivec3(1, 0, 0));
    EXPECT_EQ(parent_brick({3, 0, 0}, 1, {2, 1, 1}), glm::ivec3(1, 0, 0));
    EXPECT_EQ(parent_brick({1, 0, 0}, 1, {2, 1, 1}), glm::ivec3(0, 0, 0));
}

TEST(Residency, ValueRangesCoverTheCoreAndOneVoxelEachSide) {
    Volume v;
    v.dims = {8, 1, 1};
    v.values = VoxelData::owned(std::vector<std::uint8_t>{0, 0, 0, 0, 9, 0, 0, 0});
    const BrickLayout l = make_brick_layout(v.dims, 2, 2048); // bricks [0,2) [2,4) [4,6) [6,8)
    const std::vector<glm::vec2> r = brick_value_ranges(v, l);
    ASSERT_EQ(r.size(), 4u);
    EXPECT_EQ(r[0], glm::vec2(0, 0));
    EXPECT_EQ(r[1], glm::vec2(0, 9)); // voxel 4 is its apron
    EXPECT_EQ(r[2], glm::vec2(0, 9));
    EXPECT_EQ(r[3], glm::vec2(0, 0)); // voxel 5 .. 7
}

} // namespace
} // namespace volfuse::sampling
