// Marching cubes (geometry/marching_cubes): every one of the 256 cell cases closed and
// outward, a sphere's volume and normals (also under a mirroring transform and cut by
// the volume's border), random fields without cracks, and Colin27's head.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

#include <volfuse/io.hpp>

#include "geometry/marching_cubes.hpp"
#include "mesh_checks.hpp"
#include "testing.hpp"

namespace volfuse::geometry {
namespace {

using volfuse::testing::has_unit_normals;
using volfuse::testing::is_closed;
using volfuse::testing::mean_normal_agreement;
using volfuse::testing::signed_volume;

constexpr double kPi = std::numbers::pi;

// A volume of `dims` whose voxel (i, j, k) holds field(world_from_index * (i, j, k)).
template <typename Field>
Volume sampled(const glm::ivec3& dims, const glm::dmat4& world_from_index, Field field) {
    Volume v;
    v.dims = dims;
    v.world_from_index = world_from_index;
    std::vector<float> values(v.voxel_count());
    std::size_t at = 0;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i)
                values[at++] =
                    float(field(glm::dvec3(world_from_index * glm::dvec4(i, j, k, 1))));
    v.values = std::move(values);
    v.compute_range();
    v.source = "procedural:test";
    return v;
}

TEST(MarchingCubes, EveryCellCaseIsClosedAndOutward) {
    // One cell (2 x 2 x 2 voxels), corner c inside when bit c of the case is set. The
    // outside around the volume closes each case's surface.
    for (int mask = 0; mask < 256; ++mask) {
        Volume v;
        v.dims = {2, 2, 2};
        std::vector<float> values;
        for (int c = 0; c < 8; ++c)
            values.push_back((mask >> c & 1) ? 1.0f : 0.0f);
        v.values = std::move(values);
        v.compute_range();
        const TriangleMesh mesh = marching_cubes(v, 0.5, glm::dmat4(1.0));
        if (mask == 0) {
            EXPECT_TRUE(mesh.triangles.empty());
            continue;
        }
        EXPECT_TRUE(is_closed(mesh)) << "case " << mask;
        EXPECT_TRUE(has_unit_normals(mesh)) << "case " << mask;
        // Each inside corner brings at least the octahedron around it, at most its cube.
        const int corners = __builtin_popcount(unsigned(mask));
        const double volume = signed_volume(mesh);
        EXPECT_GE(volume, corners * (1.0 / 6.0) - 1e-12) << "case " << mask;
        EXPECT_LE(volume, corners * 1.0 + 1e-12) << "case " << mask;
    }
}

TEST(MarchingCubes, SphereIsClosedOutwardAndHasItsVolume) {
    // Radius 8 mm on a 0.5 mm grid (16 voxels across the radius), off-centre origin.
    const double radius = 8.0;
    const glm::dvec3 centre(1.3, -0.4, 2.1);
    const glm::dmat4 world_from_index = glm::scale(
        glm::translate(glm::dmat4(1.0), glm::dvec3(-10.0, -11.0, -9.0)), glm::dvec3(0.5));
    const Volume v = sampled({44, 44, 44}, world_from_index,
                             [&](const glm::dvec3& p) { return radius - glm::length(p - centre); });
    std::vector<double> fractions;
    const TriangleMesh mesh =
        marching_cubes(v, 0.0, v.world_from_index, [&](double f) { fractions.push_back(f); });
    ASSERT_FALSE(mesh.triangles.empty());
    EXPECT_TRUE(is_closed(mesh));
    EXPECT_TRUE(has_unit_normals(mesh));
    const double ball = 4.0 / 3.0 * kPi * radius * radius * radius;
    EXPECT_NEAR(signed_volume(mesh) / ball, 1.0, 0.01);
    EXPECT_GT(mean_normal_agreement(mesh), 0.9);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        // On the sphere within a float voxel's rounding, normals pointing away from it
        // (towards lower values).
        EXPECT_NEAR(glm::length(mesh.positions[i] - centre), radius, 0.05);
        EXPECT_GT(glm::dot(mesh.normals[i], glm::normalize(mesh.positions[i] - centre)), 0.99);
    }
    // One call per slab of cells, rising to 1.
    ASSERT_EQ(fractions.size(), 45u);
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
    std::printf("sphere r = 8 mm on 44^3 at 0.5 mm: %zu triangles, volume / ball = %.5f, "
                "normal agreement %.4f\n",
                mesh.triangles.size(), signed_volume(mesh) / ball, mean_normal_agreement(mesh));
}

TEST(MarchingCubes, MirroringTransformKeepsTheSurfaceOutward) {
    const glm::dmat4 mirror = glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, 1.0, 1.0));
    const Volume v = sampled({24, 24, 24}, glm::dmat4(1.0), [](const glm::dvec3& p) {
        return 8.0 - glm::length(p - glm::dvec3(11.5));
    });
    const TriangleMesh plain = marching_cubes(v, 0.0, glm::dmat4(1.0));
    const TriangleMesh mirrored = marching_cubes(v, 0.0, mirror);
    EXPECT_TRUE(is_closed(mirrored));
    EXPECT_GT(signed_volume(plain), 0.0);
    EXPECT_NEAR(signed_volume(mirrored), signed_volume(plain), 1e-9 * signed_volume(plain));
    EXPECT_GT(mean_normal_agreement(mirrored), 0.9);
}

TEST(MarchingCubes, SurfaceReachingTheBorderIsCappedOnTheBox) {
    // A ball centred on the box's corner (index -0.5): an eighth of it lies inside, closed
    // by flat caps on the three box faces.
    const double radius = 16.0;
    const Volume v = sampled({24, 24, 24}, glm::dmat4(1.0), [&](const glm::dvec3& p) {
        return radius - glm::length(p - glm::dvec3(-0.5));
    });
    const TriangleMesh mesh = marching_cubes(v, 0.0, glm::dmat4(1.0));
    EXPECT_TRUE(is_closed(mesh));
    EXPECT_TRUE(has_unit_normals(mesh));
    const double eighth = 4.0 / 3.0 * kPi * radius * radius * radius / 8.0;
    EXPECT_NEAR(signed_volume(mesh) / eighth, 1.0, 0.01);
    for (const glm::dvec3& p : mesh.positions)
        EXPECT_GE(glm::min(p.x, glm::min(p.y, p.z)), -0.5);
    // Cap vertices take their normals from the faces: on a cap's inner part, straight out.
    int cap_normals = 0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3 p = mesh.positions[i];
        if (p.x == -0.5 && p.y > 1.0 && p.z > 1.0 && glm::length(p - glm::dvec3(-0.5)) < 12.0) {
            EXPECT_NEAR(mesh.normals[i].x, -1.0, 1e-9);
            ++cap_normals;
        }
    }
    EXPECT_GT(cap_normals, 50);
}

TEST(MarchingCubes, RandomFieldsHaveNoCracks) {
    // Noise puts every case, ambiguous faces included, next to every other.
    std::mt19937 random(3);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    for (int trial = 0; trial < 4; ++trial) {
        Volume v;
        v.dims = {13 + trial, 11, 9};
        std::vector<float> values;
        for (std::size_t i = 0; i < v.voxel_count(); ++i)
            values.push_back(value(random));
        v.values = std::move(values);
        v.compute_range();
        const TriangleMesh mesh = marching_cubes(v, 0.5, glm::dmat4(1.0));
        EXPECT_GT(mesh.triangles.size(), 1000u);
        EXPECT_TRUE(is_closed(mesh)) << "trial " << trial;
        EXPECT_TRUE(has_unit_normals(mesh)) << "trial " << trial;
        EXPECT_GT(signed_volume(mesh), 0.0);
    }
}

TEST(MarchingCubes, Colin27HeadAtIso80IsClosed) {
    const auto path = volfuse::testing::data_path("mricron/ch2.nii.gz");
    VOLFUSE_REQUIRE_DATA(path);
    const Volume v = load_volume(path);
    const auto start = std::chrono::steady_clock::now();
    const TriangleMesh mesh = marching_cubes(v, 80.0, v.world_from_index);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("Colin27 %dx%dx%d at iso 80: %zu triangles, %zu vertices, %.3f s, volume "
                "%.1f ml, normal agreement %.4f\n",
                v.dims.x, v.dims.y, v.dims.z, mesh.triangles.size(), mesh.positions.size(), seconds,
                signed_volume(mesh) / 1000.0, mean_normal_agreement(mesh));
    EXPECT_TRUE(is_closed(mesh));
    EXPECT_TRUE(has_unit_normals(mesh));
    EXPECT_GT(mean_normal_agreement(mesh), 0.9);
    // Inside the volume's box (181 x 217 x 181 mm, 1 mm voxels).
    const Box3 box = world_bounds(v.world_from_index, v.dims);
    const glm::dvec3 size = box.hi - box.lo;
    EXPECT_GT(signed_volume(mesh), 0.0);
    EXPECT_LT(signed_volume(mesh), size.x * size.y * size.z);
}

} // namespace
} // namespace volfuse::geometry
