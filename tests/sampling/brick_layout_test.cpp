// Brick layouts (which voxels each brick holds, its apron), the shelf packing of bricks
// into one atlas (no overlaps, within the texture limit), and pyramid levels under a budget.
#include <algorithm>
#include <gtest/gtest.h>
#include <random>

#include <volfuse/volume.hpp>

#include "sampling/atlas_packing.hpp"
#include "sampling/brick_layout.hpp"
#include "sampling/levels.hpp"

namespace volfuse::sampling {
namespace {

TEST(BrickLayout, AutoKeepsAVolumeWholeWhereItFits) {
    const BrickLayout l = make_brick_layout({181, 217, 181}, 0, 2048);
    EXPECT_TRUE(l.whole());
    EXPECT_EQ(l.core, glm::ivec3(181, 217, 181));
    EXPECT_EQ(l.stored(), glm::ivec3(184, 220, 184));
}

TEST(BrickLayout, AutoBricksAVolumeOverTheLimit) {
    const BrickLayout l = make_brick_layout({256, 256, 2100}, 0, 2048);
    EXPECT_EQ(l.core, glm::ivec3(kDefaultBrickSize));
    EXPECT_EQ(l.grid, glm::ivec3(3, 3, 17)); // ceil(256 / 125), ceil(2100 / 125)
    EXPECT_EQ(l.brick_count(), 153);
}

TEST(BrickLayout, AskedSizeIsCappedByTheAxisAndTheLimit) {
    const BrickLayout small = make_brick_layout({37, 5, 41}, 8, 2048);
    EXPECT_EQ(small.core, glm::ivec3(8, 5, 8)); // an axis shorter than the brick: one brick
    EXPECT_EQ(small.grid, glm::ivec3(5, 1, 6));
    const BrickLayout capped = make_brick_layout({300, 300, 300}, 200, 64);
    EXPECT_EQ(capped.stored(), glm::ivec3(64)); // 61 core + the apron
    EXPECT_EQ(capped.grid, glm::ivec3(5));
    for (std::int64_t b = 0; b < capped.brick_count(); ++b)
        EXPECT_EQ(capped.index(capped.position(b)), b);
}

// Every texel of a brick is the volume's voxel at first_voxel + texel, clamped to the edge.
TEST(BrickLayout, TexelsAreTheClampedVoxelsOfTheBrickAndItsApron) {
    Volume v;
    v.dims = {11, 7, 9};
    std::vector<float> values(v.voxel_count());
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = float(i);
    v.values = std::move(values);
    const BrickLayout l = make_brick_layout(v.dims, 4, 2048);
    for (std::int64_t b = 0; b < l.brick_count(); ++b) {
        const glm::ivec3 pos = l.position(b);
        const glm::ivec3 first = l.first_voxel(pos), size = l.stored();
        std::size_t calls = 0;
        for_each_brick_texel(v, l, pos, [&](std::size_t texel, float value) {
            const int x = int(texel % std::size_t(size.x));
            const int y = int((texel / std::size_t(size.x)) % std::size_t(size.y));
            const int z = int(texel / (std::size_t(size.x) * std::size_t(size.y)));
            const glm::ivec3 voxel =
                glm::clamp(first + glm::ivec3(x, y, z), glm::ivec3(0), v.dims - 1);
            ASSERT_EQ(value, v.at(voxel.x, voxel.y, voxel.z))
                << "brick " << b << " texel " << texel;
            ++calls;
        });
        EXPECT_EQ(calls, std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z));
    }
}

bool overlap(glm::ivec3 a0, glm::ivec3 as, glm::ivec3 b0, glm::ivec3 bs) {
    return glm::all(glm::lessThan(a0, b0 + bs)) && glm::all(glm::lessThan(b0, a0 + as));
}

TEST(AtlasPacking, BoxesNeverOverlapAndStayInsideTheExtent) {
    std::mt19937 random(7);
    std::uniform_int_distribution<int> side(1, 60);
    std::vector<glm::ivec3> sizes;
    for (int i = 0; i < 300; ++i)
        sizes.emplace_back(side(random), side(random), side(random));
    for (int i = 0; i < 40; ++i)
        sizes.emplace_back(64); // a bricked volume's equal bricks among them
    const auto placement = pack_boxes(sizes, 512);
    ASSERT_TRUE(placement);
    ASSERT_EQ(placement->origins.size(), sizes.size());
    EXPECT_TRUE(glm::all(glm::lessThanEqual(placement->extent, glm::ivec3(512))));
    double used = 0.0;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
        const glm::ivec3 o = placement->origins[i];
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(o, glm::ivec3(0))));
        EXPECT_TRUE(glm::all(glm::lessThanEqual(o + sizes[i], placement->extent)));
        for (std::size_t j = 0; j < i; ++j)
            ASSERT_FALSE(overlap(o, sizes[i], placement->origins[j], sizes[j]))
                << "boxes " << i << " and " << j;
        used += double(sizes[i].x) * sizes[i].y * sizes[i].z;
    }
    const glm::dvec3 e(placement->extent);
    EXPECT_GT(used / (e.x * e.y * e.z), 0.3); // shelf packing of mixed boxes wastes some
}

TEST(AtlasPacking, OneBoxFillsItsAtlasExactly) {
    const auto placement = pack_boxes({{184, 220, 184}}, 2048);
    ASSERT_TRUE(placement);
    EXPECT_EQ(placement->extent, glm::ivec3(184, 220, 184));
    EXPECT_EQ(placement->origins[0], glm::ivec3(0));
}

TEST(AtlasPacking, TooMuchForTheLimitIsNotPlaced) {
    EXPECT_FALSE(pack_boxes(std::vector<glm::ivec3>(9, glm::ivec3(32)), 64));
    EXPECT_TRUE(pack_boxes(std::vector<glm::ivec3>(8, glm::ivec3(32)), 64));
}

} // namespace
} // namespace volfuse::sampling

namespace volfuse::sampling {
namespace {

TEST(Levels, TheLargestVolumeGoesCoarserUntilAllFit) {
    // Two volumes of 800 and 100 bytes at level 0, each level an eighth of the one before.
    const std::vector<std::int64_t> base{800, 100};
    auto bytes = [&](std::size_t i, int level) { return base[i] >> (3 * level); };
    EXPECT_EQ(*choose_levels(bytes, {5, 5}, 1000), (std::vector<int>{0, 0}));
    EXPECT_EQ(*choose_levels(bytes, {5, 5}, 500), (std::vector<int>{1, 0})); // 100 + 100
    EXPECT_EQ(*choose_levels(bytes, {5, 5}, 150), (std::vector<int>{2, 0})); // 12 + 100
    EXPECT_EQ(*choose_levels(bytes, {5, 5}, 100), (std::vector<int>{2, 1})); // 12 + 12
    EXPECT_FALSE(choose_levels(bytes, {1, 1}, 10)); // 100 + 12 at their coarsest
}

TEST(Levels, PyramidHalvesEveryAxisUntilOneVoxel) {
    EXPECT_EQ(pyramid_dims({1, 1, 1}).size(), 1u);
    EXPECT_EQ(pyramid_dims({2, 1, 1}).size(), 2u);
    EXPECT_EQ(pyramid_dims({181, 217, 181}).size(), 8u); // 217 108 54 27 13 6 3 1
    EXPECT_EQ(pyramid_dims({181, 217, 181})[1], glm::ivec3(90, 108, 90));
    EXPECT_EQ(pyramid_dims({2048, 2048, 2048}).size(), 12u);
}

} // namespace
} // namespace volfuse::sampling
