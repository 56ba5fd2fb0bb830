// Known answers of the BSP fusion tree: two overlapping cubes, identical and single
// boxes, a nested box, and the two-volume example of thesis 002 Figure 4.7.
#include <gtest/gtest.h>

#include "fusion/render_queue.hpp"

namespace volfuse::fusion {
namespace {

TEST(Bsp, ThesisFigure47TwoVolumesAlignedInOneDimension) {
    // Two boxes overlapping in x and y, aligned in z: thesis 002 §4.6 reports 9 nodes
    // and a queue of 5 entries (and 13 fragments; we count 14 because the root's two
    // original fragments are counted too, see BspStats::fragments).
    const std::vector<ConvexPolyhedron> shapes = {
        ConvexPolyhedron::from_bounds({{0, 0, 0}, {2, 2, 2}}),
        ConvexPolyhedron::from_bounds({{1, 1, 0}, {3, 3, 2}})};
    for (PlaneScheme scheme : {PlaneScheme::fast, PlaneScheme::minimum_complexity}) {
        const BspTree tree = BspTree::build(shapes, {0, 1}, {scheme});
        EXPECT_EQ(tree.stats().nodes, 9);
        EXPECT_EQ(tree.stats().leaves, 5);
        EXPECT_EQ(tree.stats().fragments, 14);
        EXPECT_EQ(render_queue_perspective(tree, {5, 5, 5}).size(), 5u);
    }
}

TEST(Bsp, TwoOverlappingCubesMakeThreeLeaves) {
    // [0,2]^3 and [1,3] x [0,2] x [0,2]: cells A only, A and B, B only.
    const std::vector<ConvexPolyhedron> shapes = {
        ConvexPolyhedron::from_bounds({{0, 0, 0}, {2, 2, 2}}),
        ConvexPolyhedron::from_bounds({{1, 0, 0}, {3, 2, 2}})};
    for (PlaneScheme scheme : {PlaneScheme::fast, PlaneScheme::minimum_complexity}) {
        const BspTree tree = BspTree::build(shapes, {7, 9}, {scheme});
        EXPECT_EQ(tree.stats().leaves, 3);
        const auto queue = render_queue_perspective(tree, {-5, 1, 1});
        ASSERT_EQ(queue.size(), 3u);
        EXPECT_EQ(*queue[0].objects, std::vector<int>({7}));
        EXPECT_EQ(*queue[1].objects, std::vector<int>({7, 9}));
        EXPECT_EQ(*queue[2].objects, std::vector<int>({9}));
        EXPECT_NEAR(queue[1].hull->volume(), 4.0, 1e-12);
        const auto back = render_queue_orthographic(tree, {-1, 0, 0});
        EXPECT_EQ(*back[0].objects, std::vector<int>({9}));
    }
}

TEST(Bsp, IdenticalAndSingleBoxesAreOneLeaf) {
    const auto cube = ConvexPolyhedron::from_bounds({{0, 0, 0}, {1, 1, 1}});
    BspTree tree = BspTree::build({cube}, {0});
    EXPECT_EQ(tree.stats().nodes, 1);
    EXPECT_EQ(tree.stats().leaves, 1);
    tree = BspTree::build({cube, cube, cube}, {0, 1, 2});
    EXPECT_EQ(tree.stats().nodes, 1);
    ASSERT_EQ(tree.nodes()[0].objects, std::vector<int>({0, 1, 2}));
    EXPECT_FALSE(tree.nodes()[0].hull.has_open_face());
    tree = BspTree::build({}, {});
    EXPECT_EQ(tree.stats().leaves, 0);
    EXPECT_TRUE(render_queue_perspective(tree, {0, 0, 0}).empty());
}

TEST(Bsp, NestedBoxMakesShellAndCore) {
    const std::vector<ConvexPolyhedron> shapes = {
        ConvexPolyhedron::from_bounds({{0, 0, 0}, {4, 4, 4}}),
        ConvexPolyhedron::from_bounds({{1, 1, 1}, {2, 2, 2}})};
    for (PlaneScheme scheme : {PlaneScheme::fast, PlaneScheme::minimum_complexity}) {
        const BspTree tree = BspTree::build(shapes, {0, 1}, {scheme});
        double core = 0.0, shell = 0.0;
        for (const BspNode& n : tree.nodes())
            if (n.is_leaf() && !n.hull.empty())
                (n.objects.size() == 2 ? core : shell) += n.hull.volume();
        EXPECT_NEAR(core, 1.0, 1e-12);
        EXPECT_NEAR(shell, 63.0, 1e-12);
        // The inner cube's 6 planes cut the shell into at most 6 pieces (+ the core).
        EXPECT_LE(tree.stats().leaves, 7);
    }
}

} // namespace
} // namespace volfuse::fusion
