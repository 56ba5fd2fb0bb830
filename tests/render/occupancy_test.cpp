// Brick occupancy: conservative (no sample with extinction lies in an empty brick) and
// useful (bricks of pure background are empty), and a closed boundary surface.
#include <gtest/gtest.h>
#include <random>

#include "render/common/occupancy.hpp"
#include "scenes.hpp"

namespace volfuse::testing {
namespace {

TEST(Occupancy, EmptyBricksHaveNoExtinctionAnywhere) {
    auto v = blob_volume({37, 29, 21}, {1.0, 1.0, 1.0}, 11);
    SceneVolume sv = centred_volume(v, {0, 0, 1}, 0.0, {1, 1, 1}, 0.5);
    const render::BrickOccupancy occ = render::compute_occupancy(sv);
    EXPECT_EQ(occ.bricks, (v->dims + render::kBrickSize - 1) / render::kBrickSize);
    EXPECT_GT(occ.occupied_count, 0u);
    EXPECT_LT(occ.occupied_count, occ.occupied.size()); // blobs leave empty corners
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 20000; ++n) {
        const glm::dvec3 p = glm::dvec3(u(rng), u(rng), u(rng)) * glm::dvec3(v->dims) - 0.5;
        const glm::ivec3 b =
            glm::clamp(glm::ivec3(glm::floor((p + 0.5) / double(render::kBrickSize))),
                       glm::ivec3(0), occ.bricks - 1);
        if (occ.at(b.x, b.y, b.z))
            continue;
        const double sigma = sv.tf.sample(sv.normalize(sample_trilinear(*v, p))).a;
        ASSERT_EQ(sigma, 0.0) << "sample at index " << p.x << "," << p.y << "," << p.z
                              << " in empty brick";
    }
}

TEST(Occupancy, BricksAreThoseWhoseWindowTheTransferFunctionSees) {
    // The separable min/max passes against each brick's (4 + 2)^3 window read directly,
    // on dims that are no multiple of the brick size.
    auto v = blob_volume({37, 29, 21}, {1.0, 1.0, 1.0}, 5);
    SceneVolume sv = centred_volume(v, {0, 0, 1}, 0.0, {1, 1, 1}, 0.5);
    const render::BrickOccupancy occ = render::compute_occupancy(sv);
    std::size_t count = 0;
    for (int bz = 0; bz < occ.bricks.z; ++bz)
        for (int by = 0; by < occ.bricks.y; ++by)
            for (int bx = 0; bx < occ.bricks.x; ++bx) {
                const glm::ivec3 b(bx, by, bz);
                const glm::ivec3 lo = glm::max(b * render::kBrickSize - 1, glm::ivec3(0));
                const glm::ivec3 hi = glm::min((b + 1) * render::kBrickSize, v->dims - 1);
                float mn = v->at(lo.x, lo.y, lo.z), mx = mn;
                for (int k = lo.z; k <= hi.z; ++k)
                    for (int j = lo.y; j <= hi.y; ++j)
                        for (int i = lo.x; i <= hi.x; ++i) {
                            mn = std::min(mn, v->at(i, j, k));
                            mx = std::max(mx, v->at(i, j, k));
                        }
                const bool expected = sv.tf.any_extinction(sv.normalize(mn), sv.normalize(mx));
                EXPECT_EQ(occ.at(bx, by, bz), expected) << "brick " << bx << "," << by << "," << bz;
                count += expected ? 1 : 0;
            }
    EXPECT_EQ(occ.occupied_count, count);
    EXPECT_GT(count, 0u);
    EXPECT_LT(count, occ.occupied.size());
}

TEST(Occupancy, BoundaryOfOneBrickIsACube) {
    constexpr int n = render::kBrickSize;
    auto v = std::make_shared<Volume>();
    v->dims = {n, n, n};
    v->values = std::vector<float>(std::size_t(n * n * n), 1.0f);
    v->compute_range();
    SceneVolume sv;
    sv.volume = v;
    sv.window_lo = 0.0;
    sv.window_hi = 2.0;
    const render::BrickOccupancy occ = render::compute_occupancy(sv);
    ASSERT_EQ(occ.occupied_count, 1u);
    std::vector<glm::vec3> tris;
    render::append_occupancy_boundary(sv, occ, tris);
    ASSERT_EQ(tris.size(), 36u); // 6 faces x 2 triangles
    // Each face lies on the box and overlaps its neighbours by half a voxel within its plane:
    // every coordinate is on the box's plane or half a voxel beyond it.
    for (const glm::vec3& p : tris)
        for (int a = 0; a < 3; ++a) {
            bool on_box_or_beyond = false;
            for (float x : {-1.0f, -0.5f, n - 0.5f, float(n)})
                on_box_or_beyond = on_box_or_beyond || std::abs(p[a] - x) < 1e-5f;
            EXPECT_TRUE(on_box_or_beyond) << p[a];
        }
}

} // namespace
} // namespace volfuse::testing

namespace volfuse::testing {
namespace {

TEST(Occupancy, CoplanarFacesAreMerged) {
    // A full 3x2x1 slab of bricks: its six sides merge into one rectangle each.
    constexpr int n = render::kBrickSize;
    auto v = std::make_shared<Volume>();
    v->dims = {3 * n, 2 * n, n};
    v->values = std::vector<float>(v->voxel_count(), 1.0f);
    v->compute_range();
    SceneVolume sv;
    sv.volume = v;
    sv.window_lo = 0.0;
    sv.window_hi = 2.0;
    std::vector<glm::vec3> tris;
    render::append_occupancy_boundary(sv, render::compute_occupancy(sv), tris);
    EXPECT_EQ(tris.size(), 36u);
}

TEST(Occupancy, CavitiesAreFilledButOpenPocketsAreNot) {
    // A hollow cube of bricks (shell one brick thick) around an enclosed empty brick, and a
    // second empty brick connected to the outside through a hole in the shell.
    render::BrickOccupancy occ;
    occ.bricks = {5, 3, 3};
    occ.occupied.assign(45, 1);
    auto at = [&](int x, int y, int z) {
        return (std::size_t(z) * 3 + std::size_t(y)) * 5 + std::size_t(x);
    };
    occ.occupied[at(1, 1, 1)] = 0; // enclosed
    occ.occupied[at(3, 1, 1)] = 0; // open: its +x neighbour is a hole to the outside
    occ.occupied[at(4, 1, 1)] = 0;
    const std::vector<std::uint8_t> solid = render::fill_cavities(occ);
    EXPECT_EQ(solid[at(1, 1, 1)], 1);
    EXPECT_EQ(solid[at(3, 1, 1)], 0);
    EXPECT_EQ(solid[at(4, 1, 1)], 0);
    EXPECT_EQ(solid[at(0, 0, 0)], 1);
}

} // namespace
} // namespace volfuse::testing
