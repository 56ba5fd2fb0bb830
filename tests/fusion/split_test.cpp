// Convex polyhedra and plane splitting: known volumes of cut cubes, planes off the
// cube and along a face within the on-plane threshold, boxes from index matrices.
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <random>

#include "fusion/split.hpp"

namespace volfuse::fusion {
namespace {

constexpr double kEps = 1e-9;

ConvexPolyhedron unit_cube() {
    return ConvexPolyhedron::from_bounds({{0, 0, 0}, {1, 1, 1}});
}

int count_cut_faces(const ConvexPolyhedron& p) {
    int n = 0;
    for (const Face& f : p.faces())
        n += f.boundary == kCutFace;
    return n;
}

TEST(ConvexPolyhedron, UnitCubeMeasures) {
    const ConvexPolyhedron c = unit_cube();
    ASSERT_EQ(c.faces().size(), 6u);
    EXPECT_NEAR(c.volume(), 1.0, 1e-14);
    EXPECT_TRUE(c.contains({0.5, 0.5, 0.5}));
    EXPECT_FALSE(c.contains({1.5, 0.5, 0.5}));
    EXPECT_TRUE(c.has_open_face());
    for (const Face& f : c.faces()) // outward normals: the centre is behind every face
        EXPECT_LT(f.plane.distance({0.5, 0.5, 0.5}), 0.0);
    const Bounds3 b = c.bounds();
    EXPECT_EQ(b.lo, glm::dvec3(0.0));
    EXPECT_EQ(b.hi, glm::dvec3(1.0));
}

TEST(ConvexPolyhedron, BoxSpansHalfVoxelBeyondCentres) {
    // dims 4 x 2 x 3, spacing 2 x 1 x 0.5: the box is 8 x 2 x 1.5 = 24, centred at the
    // mean voxel centre. A mirroring matrix (x negated, as LPS sources) gives the same.
    glm::dmat4 m = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0, 1.0, 0.5));
    m[3] = glm::dvec4(10.0, 0.0, 0.0, 1.0);
    const ConvexPolyhedron box = ConvexPolyhedron::from_box(m, {4, 2, 3});
    EXPECT_NEAR(box.volume(), 24.0, 1e-12);
    EXPECT_NEAR(box.bounds().lo.x, 10.0 - 1.0, 1e-12);
    EXPECT_NEAR(box.bounds().hi.x, 10.0 + 7.0, 1e-12);
    glm::dmat4 mirrored = m;
    mirrored[0] = -mirrored[0];
    const ConvexPolyhedron mb = ConvexPolyhedron::from_box(mirrored, {4, 2, 3});
    EXPECT_NEAR(mb.volume(), 24.0, 1e-12);
    EXPECT_TRUE(mb.contains({10.0 - 3.0, 0.5, 0.5}));
    EXPECT_FALSE(mb.contains({10.0 + 3.0, 0.5, 0.5}));
}

TEST(Split, AxisPlaneThroughCube) {
    const SplitResult r = split(unit_cube(), Plane::through({0.3, 0, 0}, {1, 0, 0}), kEps);
    EXPECT_NEAR(r.front.volume(), 0.7, 1e-14);
    EXPECT_NEAR(r.back.volume(), 0.3, 1e-14);
    // 6 faces each: the four cut side faces, the kept original end, and the cap.
    EXPECT_EQ(r.front.faces().size(), 6u);
    EXPECT_EQ(r.back.faces().size(), 6u);
    EXPECT_EQ(count_cut_faces(r.front), 1);
    EXPECT_EQ(count_cut_faces(r.back), 1);
    for (const Face& f : r.front.faces())
        EXPECT_EQ(f.open, f.boundary != kCutFace) << "cap is closed, the rest stay open";
    EXPECT_TRUE(r.front.contains({0.9, 0.5, 0.5}));
    EXPECT_FALSE(r.front.contains({0.1, 0.5, 0.5}));
    EXPECT_TRUE(r.back.contains({0.1, 0.5, 0.5}));
}

TEST(Split, DiagonalPlaneMakesHexagonalCap) {
    const SplitResult r = split(unit_cube(), Plane::through({0.5, 0.5, 0.5}, {1, 1, 1}), kEps);
    EXPECT_NEAR(r.front.volume(), 0.5, 1e-14);
    EXPECT_NEAR(r.back.volume(), 0.5, 1e-14);
    for (const Face& f : r.back.faces())
        if (f.boundary == kCutFace) {
            EXPECT_EQ(f.vertices.size(), 6u);
            EXPECT_NEAR(glm::dot(f.plane.normal, glm::normalize(glm::dvec3(1, 1, 1))), 1.0, 1e-14);
        }
}

TEST(Split, PlaneThroughEdgesAndCorners) {
    // x + y = 1 passes through two vertical edges: two prisms of volume 1/2.
    SplitResult r = split(unit_cube(), Plane::through({1, 0, 0}, {1, 1, 0}), kEps);
    EXPECT_NEAR(r.front.volume(), 0.5, 1e-14);
    EXPECT_NEAR(r.back.volume(), 0.5, 1e-14);
    EXPECT_EQ(r.front.faces().size(), 5u);
    // x + y + z = 1 cuts off the corner tetrahedron through three cube corners: 1/6.
    r = split(unit_cube(), Plane::through({1, 0, 0}, {1, 1, 1}), kEps);
    EXPECT_NEAR(r.back.volume(), 1.0 / 6.0, 1e-14);
    EXPECT_NEAR(r.front.volume(), 5.0 / 6.0, 1e-14);
    EXPECT_EQ(r.back.faces().size(), 4u);
}

TEST(Split, PlaneOffTheCube) {
    SplitResult r = split(unit_cube(), Plane::through({2, 0, 0}, {1, 0, 0}), kEps);
    EXPECT_TRUE(r.front.empty());
    EXPECT_NEAR(r.back.volume(), 1.0, 1e-14);
    r = split(unit_cube(), Plane::through({-2, 0, 0}, {1, 0, 0}), kEps);
    EXPECT_TRUE(r.back.empty());
    EXPECT_EQ(r.front.faces().size(), 6u);
    EXPECT_EQ(classify(unit_cube(), Plane::through({-2, 0, 0}, {1, 0, 0}), kEps), Side::front);
}

TEST(Split, PlaneAlongFaceWithinThresholdIsNotACut) {
    // The +x face is 0.4 eps off the plane: the cube goes whole to one side, decided
    // by which side its body is on, whichever way the plane faces.
    for (double offset : {-0.4 * kEps, 0.0, 0.4 * kEps}) {
        const Plane p = Plane::through({1.0 + offset, 0, 0}, {1, 0, 0});
        SplitResult r = split(unit_cube(), p, kEps);
        EXPECT_TRUE(r.front.empty());
        ASSERT_FALSE(r.back.empty());
        EXPECT_EQ(r.back.faces().size(), 6u);
        int on = 0;
        for (const Face& f : r.back.faces())
            on += face_on_plane(f, p, kEps);
        EXPECT_EQ(on, 1);
        r = split(unit_cube(), p.flipped(), kEps);
        EXPECT_TRUE(r.back.empty());
        EXPECT_EQ(r.front.faces().size(), 6u);
    }
    // Just beyond the threshold it is a (thin) cut.
    const SplitResult thin =
        split(unit_cube(), Plane::through({1.0 - 3 * kEps, 0, 0}, {1, 0, 0}), kEps);
    EXPECT_NEAR(thin.front.volume(), 3 * kEps, 1e-15);
}

TEST(Split, VolumesAddUpOverRandomPlanes) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 2.0);
    std::normal_distribution<double> g;
    int spanning = 0;
    for (int i = 0; i < 500; ++i) {
        const Plane p = Plane::through({u(rng), u(rng), u(rng)}, {g(rng), g(rng), g(rng)});
        const SplitResult r = split(unit_cube(), p, kEps);
        EXPECT_NEAR(r.front.volume() + r.back.volume(), 1.0, 1e-12);
        if (!r.front.empty() && !r.back.empty()) {
            ++spanning;
            // Split again: the four pieces still add up.
            const Plane q = Plane::through({u(rng), u(rng), u(rng)}, {g(rng), g(rng), g(rng)});
            const SplitResult a = split(r.front, q, kEps);
            const SplitResult b = split(r.back, q, kEps);
            EXPECT_NEAR(a.front.volume() + a.back.volume() + b.front.volume() + b.back.volume(),
                        1.0, 1e-12);
        }
    }
    EXPECT_GT(spanning, 100);
}

TEST(ConvexPolyhedron, FromHalfspaces) {
    // The unit cube cut by x + y + z <= 1: the corner tetrahedron, 1/6.
    const ConvexPolyhedron t = ConvexPolyhedron::from_halfspaces(
        {{0, 0, 0}, {1, 1, 1}}, {Plane::through({1, 0, 0}, {1, 1, 1})});
    EXPECT_NEAR(t.volume(), 1.0 / 6.0, 1e-14);
    int clip_faces = 0;
    for (const Face& f : t.faces())
        clip_faces += f.boundary == 6;
    EXPECT_EQ(clip_faces, 1);
    // A half-space missing the box leaves nothing.
    EXPECT_TRUE(ConvexPolyhedron::from_halfspaces({{0, 0, 0}, {1, 1, 1}},
                                                  {Plane::through({-1, 0, 0}, {1, 0, 0})})
                    .empty());
}

} // namespace
} // namespace volfuse::fusion
