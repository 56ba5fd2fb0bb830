// The rules of adaptive sampling (sampling/adaptive_slices.hpp) against seed 000: the
// slice-index rule against the paper's Table 1, the synthesis weights against Figure 5's
// example, and the pyramid's reconstruction of smooth functions within the error the
// subdivision scheme leaves, derived below.
#include <cmath>
#include <functional>
#include <gtest/gtest.h>

#include "sampling/adaptive_slices.hpp"

namespace volfuse::sampling {
namespace {

TEST(AdaptiveSlices, SliceLevelsReproduceTable1) {
    // Table 1 (lmax = 3): l_slice and 2^(l_slice + 1) for slice indices 0 … 8.
    const int levels[9] = {3, 0, 1, 0, 2, 0, 1, 0, 3};
    const int distances[9] = {16, 2, 4, 2, 8, 2, 4, 2, 16};
    for (int i = 0; i <= 8; ++i) {
        EXPECT_EQ(slice_level(i, 3), levels[i]) << "slice " << i;
        EXPECT_EQ(1 << (slice_level(i, 3) + 1), distances[i]) << "slice " << i;
    }
    EXPECT_EQ(slice_level(48, 3), 3); // bounded by lmax
    EXPECT_EQ(slice_level(48, 5), 4);
    EXPECT_EQ(slice_level(7, 0), 0); // lmax 0: every slice alike
}

TEST(AdaptiveSlices, TheLastSliceSamplesEveryLevel) {
    EXPECT_EQ(last_slice_index(1, 3), 0);
    EXPECT_EQ(last_slice_index(8, 3), 8); // slices 0 … 7 need index 7, rounded up to 8
    EXPECT_EQ(last_slice_index(9, 3), 8);
    EXPECT_EQ(last_slice_index(10, 3), 16);
    EXPECT_EQ(last_slice_index(10, 0), 9);
    for (std::int64_t n = 1; n < 40; ++n)
        EXPECT_EQ(slice_level(last_slice_index(n, 3), 3), 3) << n;
}

TEST(AdaptiveSlices, SkippingNeverPassesTheStoredDistance) {
    // From any slice, a pixel storing distance d next takes part at most max(d, 1) slices
    // later and at most 2^lmax; and exactly where slice_takes_part says.
    for (int lmax = 0; lmax <= 4; ++lmax)
        for (std::int64_t i = 0; i < 64; ++i)
            for (double d : {1.0, 1.5, 2.0, 3.0, 4.0, 5.5, 8.0, 16.0, 40.0}) {
                const std::int64_t k = next_slice_distance(i, d, lmax);
                EXPECT_GE(k, 1);
                EXPECT_LE(double(k), std::max(d, 1.0)) << i << " " << d << " " << lmax;
                EXPECT_LE(k, std::int64_t(1) << lmax);
                for (std::int64_t j = i + 1; j < i + k; ++j)
                    EXPECT_FALSE(slice_takes_part(d, slice_level(j, lmax), lmax));
            }
    // Figure 2's example: distance 4 stored on slice 0 skips slices 1 … 3.
    EXPECT_EQ(next_slice_distance(0, 4.0, 3), 4);
    EXPECT_EQ(next_slice_distance(5, 8.0, 3), 3); // aligned: the next multiple of 8
}

// The walk's loop count, by hand for slices 0 … 7 of a tile of 8 x 8 (lmax 3: coarse sides 6,
// 4, 3 with the apron; 61 coarse pixels). Eight lanes: 8 turns over the pixels, 5, 2, 2 over
// the levels' and 8 over the coarse pixels; the rays, the coarse nexts and the image once
// (24); a slice 1 + 3 x 8 + 8 = 33; the levels 1 + 2 turns each, slice 0 all
// three (21), slice 4 two (16), the six others level 1 (11). One lane a pixel: every list one
// turn.
TEST(AdaptiveSlices, WalkIterationsCountEveryLoopTurn) {
    EXPECT_EQ(slice_walk_iterations(7, 0, 8, 64), 8);
    EXPECT_EQ(slice_walk_iterations(7, 3, 8, 8), 24 + 8 * 33 + 21 + 16 + 6 * 11);
    EXPECT_EQ(slice_walk_iterations(7, 3, 8, 64), 3 + 8 * 5 + 9 + 6 + 6 * 3);
}

TEST(AdaptiveSlices, SynthesisWeightsReproduceFigure5) {
    // s_0[4, 1] = 3/16 s_1[1, 0] + 9/16 s_1[2, 0] + 1/16 s_1[1, 1] + 3/16 s_1[2, 1].
    const SynthesisTaps t = synthesis_taps(4, 1);
    const std::array<std::array<int, 2>, 4> pixels{{{2, 0}, {1, 0}, {2, 1}, {1, 1}}};
    EXPECT_EQ(t.pixel, pixels);
    EXPECT_DOUBLE_EQ(t.weight[0], 9.0 / 16.0);
    EXPECT_DOUBLE_EQ(t.weight[1], 3.0 / 16.0);
    EXPECT_DOUBLE_EQ(t.weight[2], 3.0 / 16.0);
    EXPECT_DOUBLE_EQ(t.weight[3], 1.0 / 16.0);
}

TEST(AdaptiveSlices, SynthesisWeightsHaveLinearPrecision) {
    // For every pixel, apron included, the weights sum to 1 and their centroid of the coarse
    // pixels' rays is the fine pixel's ray: linear functions are synthesised exactly.
    for (int l = 0; l < 4; ++l)
        for (int y = -1; y < 9; ++y)
            for (int x = -1; x < 9; ++x) {
                const SynthesisTaps t = synthesis_taps(x, y);
                double sum = 0.0, cx = 0.0, cy = 0.0;
                for (int k = 0; k < 4; ++k) {
                    sum += t.weight[std::size_t(k)];
                    cx += t.weight[std::size_t(k)] * level_pixel_centre(l + 1, t.pixel[k][0]);
                    cy += t.weight[std::size_t(k)] * level_pixel_centre(l + 1, t.pixel[k][1]);
                }
                EXPECT_DOUBLE_EQ(sum, 1.0);
                EXPECT_DOUBLE_EQ(cx, level_pixel_centre(l, x));
                EXPECT_DOUBLE_EQ(cy, level_pixel_centre(l, y));
            }
}

// Level-0 pixel (x, y) synthesised from samples of f at the rays of level lmax alone.
double synthesised(const std::function<double(double, double)>& f, int lmax, int l, int x, int y) {
    if (l == lmax)
        return f(level_pixel_centre(l, x), level_pixel_centre(l, y));
    const SynthesisTaps t = synthesis_taps(x, y);
    double v = 0.0;
    for (int k = 0; k < 4; ++k)
        v += t.weight[std::size_t(k)] * synthesised(f, lmax, l + 1, t.pixel[k][0], t.pixel[k][1]);
    return v;
}

// The error the pyramid leaves. Along one axis a synthesis step from coarse spacing H is
// 3/4 f(c) + 1/4 f(c -+ H) for the point c -+ H/4; by Taylor's theorem about that point the
// first-order terms cancel and the rest is 3/32 H^2 f''(xi). The 2D step is this along x,
// then along y on values that are themselves such combinations, so it adds at most
// 3/32 H^2 (max|f_xx| + max|f_yy|); later steps are convex combinations and keep earlier
// errors' bound. From level lmax down to 0, H = 2^lmax … 2 level-0 pixels:
// sum 3/32 H^2 = (4^lmax - 1) / 8 times (max|f_xx| + max|f_yy|). For f = x^2 every step's
// error is exactly 3/16 H^2, so the synthesis is x^2 + (4^lmax - 1) / 4.
TEST(AdaptivePyramid, ReproducesAQuadraticUpToTheDerivedOffset) {
    for (int lmax = 1; lmax <= 4; ++lmax) {
        const double offset = (std::pow(4.0, lmax) - 1.0) / 4.0;
        for (int y = 0; y < 20; ++y)
            for (int x = 0; x < 20; ++x) {
                const double px = level_pixel_centre(0, x);
                EXPECT_NEAR(synthesised([](double a, double) { return a * a; }, lmax, 0, x, y),
                            px * px + offset, 1e-9 * px * px + 1e-9);
            }
    }
}

TEST(AdaptivePyramid, ReconstructsASmoothFunctionWithinTheDerivedBound) {
    // f = sin(x / 20) cos(y / 25) + 0.3 x / 64: |f_xx| <= 1/400, |f_yy| <= 1/625.
    const auto f = [](double x, double y) {
        return std::sin(x / 20.0) * std::cos(y / 25.0) + 0.3 * x / 64.0;
    };
    for (int lmax = 1; lmax <= 4; ++lmax) {
        const double bound = (std::pow(4.0, lmax) - 1.0) / 8.0 * (1.0 / 400.0 + 1.0 / 625.0);
        double worst = 0.0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                worst = std::max(worst,
                                 std::abs(synthesised(f, lmax, 0, x, y) -
                                          f(level_pixel_centre(0, x), level_pixel_centre(0, y))));
        std::cout << "[pyramid] lmax " << lmax << ": largest error " << worst << ", bound " << bound
                  << "\n";
        EXPECT_LE(worst, bound);
        EXPECT_GT(worst, bound / 20.0); // the bound is the error's size, not a loose guess
    }
}

} // namespace
} // namespace volfuse::sampling
