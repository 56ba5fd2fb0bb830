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
    EXPECT_EQ(occ.bricks, glm::ivec3(5, 4, 3));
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

TEST(Occupancy, BoundaryOfOneBrickIsACube) {
    auto v = std::make_shared<Volume>();
    v->dims = {8, 8, 8};
    v->values.assign(512, 1.0f);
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
    for (const glm::vec3& p : tris)
        for (int a = 0; a < 3; ++a)
            EXPECT_TRUE(p[a] == -0.5f || p[a] == 7.5f);
}

} // namespace
} // namespace volfuse::testing
