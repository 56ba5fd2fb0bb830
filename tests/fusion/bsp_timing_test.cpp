// BSP build cost: the time to build the tree over 16 densely overlapping random boxes
// with both plane-selection schemes (issue 3 asks for < 20 ms; printed, not asserted,
// since CI machines vary), and tree complexity against the number of volumes, dense
// and sparse, as in thesis 002 Figure 4.3. Asserts only the tree's shape invariants.
#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>

#include "fusion/bsp.hpp"
#include "fusion/random_scenes.hpp"

namespace volfuse::fusion {
namespace {

constexpr int kRepeats = 5; // scenes averaged per table row

const char* name_of(PlaneScheme s) {
    return s == PlaneScheme::fast ? "fast" : "min-complexity";
}

void expect_tree_shape(const BspTree& tree) {
    const BspStats& s = tree.stats();
    EXPECT_EQ(s.nodes % 2, 1) << "a binary tree whose inner nodes all have two children";
    EXPECT_LE(s.leaves, (s.nodes + 1) / 2);
    EXPECT_GE(s.fragments, s.leaves);
}

TEST(BspTiming, SixteenDenseBoxes) {
    for (PlaneScheme scheme : {PlaneScheme::fast, PlaneScheme::minimum_complexity}) {
        std::mt19937_64 rng(16);
        double best = 1e300, sum = 0.0;
        long nodes = 0;
        for (int r = 0; r < kRepeats; ++r) {
            const auto shapes = shapes_of(random_boxes(rng, 16, Density::dense, false));
            double scene_best = 1e300; // best of 3 builds: the machine may be shared
            for (int k = 0; k < 3; ++k) {
                const BspTree tree = BspTree::build(shapes, iota_ids(16), {scheme});
                expect_tree_shape(tree);
                scene_best = std::min(scene_best, tree.stats().build_ms);
                if (k == 0)
                    nodes += tree.stats().nodes;
            }
            best = std::min(best, scene_best);
            sum += scene_best;
        }
        std::printf(
            "16 dense boxes, %-14s: build %.2f ms fastest scene, %.2f ms mean, %ld nodes mean\n",
            name_of(scheme), best, sum / kRepeats, nodes / kRepeats);
    }
}

TEST(BspTiming, ComplexityAgainstVolumeCount) {
    std::printf("%-6s %-14s %3s %8s %8s %9s %9s %8s\n", "scene", "scheme", "n", "nodes", "leaves",
                "fragments", "polygons", "ms");
    for (Density density : {Density::dense, Density::sparse})
        for (PlaneScheme scheme : {PlaneScheme::fast, PlaneScheme::minimum_complexity})
            for (int n = 1; n <= 16; ++n) {
                std::mt19937_64 rng(1000 + std::uint64_t(n)); // same scenes for both schemes
                BspStats mean;
                for (int r = 0; r < kRepeats; ++r) {
                    const auto shapes = shapes_of(random_boxes(rng, n, density, false));
                    const BspTree tree = BspTree::build(shapes, iota_ids(std::size_t(n)), {scheme});
                    expect_tree_shape(tree);
                    if (n == 1) {
                        EXPECT_EQ(tree.stats().nodes, 1);
                    }
                    mean.nodes += tree.stats().nodes;
                    mean.leaves += tree.stats().leaves;
                    mean.fragments += tree.stats().fragments;
                    mean.polygons += tree.stats().polygons;
                    mean.build_ms += tree.stats().build_ms;
                }
                std::printf("%-6s %-14s %3d %8d %8d %9ld %9ld %8.3f\n",
                            density == Density::dense ? "dense" : "sparse", name_of(scheme), n,
                            mean.nodes / kRepeats, mean.leaves / kRepeats,
                            mean.fragments / kRepeats, mean.polygons / kRepeats,
                            mean.build_ms / kRepeats);
            }
}

} // namespace
} // namespace volfuse::fusion
