// The shading gradient (reference::world_gradient, the formula the GL shaders copy):
// for a field linear in world space, central differences one voxel apart along the index
// axes, mapped by the inverse transpose of world_from_index's linear part, recover the
// world gradient of s exactly, whatever the rotation and anisotropic spacing.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "reference/ray_integrator.hpp"
#include "test_scenes.hpp"

namespace volfuse {
namespace {

TEST(ReferenceGradient, LinearWorldFieldUnderRotationAndAnisotropy) {
    const glm::dvec3 slope(0.3, -0.2, 0.5); // value units per world unit
    glm::dmat4 world_from_index =
        glm::translate(glm::dmat4(1.0), glm::dvec3(-3.0, 1.0, 2.0)) *
        glm::rotate(glm::dmat4(1.0), glm::radians(35.0), glm::normalize(glm::dvec3(2, 1, -1))) *
        glm::scale(glm::dmat4(1.0), glm::dvec3(0.7, 1.3, 2.1));
    const auto world = [&](int i, int j, int k) {
        return glm::dvec3(world_from_index * glm::dvec4(i, j, k, 1.0));
    };
    const auto volume = testing::make_volume(
        {12, 10, 8}, [&](int i, int j, int k) { return 50.0 + glm::dot(slope, world(i, j, k)); },
        world_from_index);
    // Window wide enough that s never clamps: s = (v - lo) / (hi - lo).
    const double lo = 0.0, hi = 100.0;
    SceneVolume sv = testing::scene_volume(volume, TransferFunction(), lo, hi);
    const reference::PreparedVolume pv = reference::prepare_volume(sv);
    // Interior points (their +-1 neighbours stay inside the voxel centres), off-grid.
    for (const glm::dvec3 p : {glm::dvec3(3.3, 4.7, 2.2), glm::dvec3(8.9, 1.1, 5.5)}) {
        const glm::dvec3 g = reference::world_gradient(pv, p);
        const glm::dvec3 want = slope / (hi - lo);
        for (int a = 0; a < 3; ++a)
            // Voxel values are float (~1e-6 of ~60): 1e-7 after the / 2 / 100 and the map.
            EXPECT_NEAR(g[a], want[a], 1e-7) << "axis " << a;
    }
}

TEST(ReferenceGradient, EdgeNeighboursRepeatTheEdgeVoxel) {
    // Values i along x; at index x = 0 the -1 neighbour clamps to the edge voxel, so the
    // central difference is (1 - 0) / 2 = 0.5 per index unit, not 1 (the GL CLAMP_TO_EDGE
    // fetch does the same).
    const auto volume = testing::make_volume(
        {4, 3, 3}, [](int i, int, int) { return double(i); }, glm::dmat4(1.0));
    SceneVolume sv = testing::scene_volume(volume, TransferFunction(), 0.0, 3.0);
    const reference::PreparedVolume pv = reference::prepare_volume(sv);
    EXPECT_NEAR(reference::world_gradient(pv, {0.0, 1.0, 1.0}).x, 0.5 / 3.0, 1e-12);
    EXPECT_NEAR(reference::world_gradient(pv, {1.0, 1.0, 1.0}).x, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(reference::world_gradient(pv, {1.0, 1.0, 1.0}).y, 0.0, 1e-12);
}

} // namespace
} // namespace volfuse
