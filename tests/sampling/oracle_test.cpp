// The exact distance transform against brute force, and the sampling-distance oracle: the
// minimum oracle's ones, the data oracle's powers of two that never step past a voxel whose
// opacity gradient passes the threshold, capped at 2^lmax, and its reach field, which never
// does either wherever it is interpolated.
#include <algorithm>
#include <bit>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <limits>
#include <random>

#include <volfuse/volume.hpp>

#include "sampling/distance_transform.hpp"
#include "sampling/opacity_span.hpp"
#include "sampling/oracle.hpp"

namespace volfuse::sampling {
namespace {

// A small grid, and one whose lines along y and z fill several bundles of 16 along x (with a
// remainder of 5) and are split over threads.
TEST(DistanceTransform, MatchesBruteForceWithAnisotropicSpacing) {
    for (const glm::ivec3 dims : {glm::ivec3(9, 7, 5), glm::ivec3(37, 30, 40)}) {
        const glm::dvec3 spacing(1.0, 2.5, 0.75);
        std::mt19937 random(5);
        std::vector<std::uint8_t> feature(std::size_t(dims.x * dims.y * dims.z), 0);
        std::vector<glm::ivec3> points;
        for (int n = 0; n < 6; ++n) {
            const glm::ivec3 p(int(random() % unsigned(dims.x)), int(random() % unsigned(dims.y)),
                               int(random() % unsigned(dims.z)));
            feature[std::size_t((p.z * dims.y + p.y) * dims.x + p.x)] = 1;
            points.push_back(p);
        }
        std::vector<float> d;
        distance_transform(feature, dims, spacing, d);
        for (int z = 0; z < dims.z; ++z)
            for (int y = 0; y < dims.y; ++y)
                for (int x = 0; x < dims.x; ++x) {
                    double best = std::numeric_limits<double>::infinity();
                    for (const glm::ivec3& p : points)
                        best = std::min(best,
                                        glm::length(glm::dvec3(glm::ivec3(x, y, z) - p) * spacing));
                    ASSERT_NEAR(d[std::size_t((z * dims.y + y) * dims.x + x)], best, 1e-4)
                        << dims.x << "x" << dims.y << "x" << dims.z << " at " << x << " " << y
                        << " " << z;
                }
    }
}

TEST(DistanceTransform, NoFeatureIsInfinitelyFar) {
    std::vector<float> d(3, 0.0f); // resized to the grid
    distance_transform(std::vector<std::uint8_t>(8, 0), {2, 2, 2}, glm::dvec3(1.0), d);
    ASSERT_EQ(d.size(), 8u);
    for (float x : d)
        EXPECT_TRUE(std::isinf(x));
}

// A 64^3 volume whose values step from 0 to 1 on a sphere of radius 10 voxels at the centre;
// opacity = value, so the feature voxels are the sphere's shell.
Volume sphere() {
    Volume v;
    v.dims = {64, 64, 64};
    std::vector<float> values;
    for (int k = 0; k < 64; ++k)
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i)
                values.push_back(glm::length(glm::dvec3(i, j, k) - 31.5) < 10.0 ? 1.0f : 0.0f);
    v.values = std::move(values);
    v.compute_range();
    return v;
}

TEST(Oracle, MinimumAlwaysAnswersOne) {
    OracleOptions o;
    o.kind = OracleKind::Minimum;
    const OracleField f = compute_oracle(
        sphere(), glm::dmat4(1.0), [](double x) { return x; }, o);
    EXPECT_EQ(f.cells, glm::ivec3(64)); // cells of 1 voxel: 64 <= 256 an axis
    for (std::uint8_t s : f.steps)
        EXPECT_EQ(s, 1);
}

TEST(Oracle, DataNeverStepsPastAFeature) {
    const Volume v = sphere();
    const glm::dmat4 m = glm::scale(glm::dmat4(1.0), glm::dvec3(0.5)); // 0.5 mm voxels
    OracleOptions o;
    o.lmax = 3;
    o.base_step = 0.25; // half a voxel
    o.cell = 2;
    const OracleField f = compute_oracle(
        v, m, [](double x) { return x; }, o);
    ASSERT_EQ(f.cell, 2);
    EXPECT_GT(f.features, 0u);
    // The feature voxels: where the value has a neighbour on the other side of the shell.
    std::vector<glm::dvec3> shell;
    for (int k = 1; k < 63; ++k)
        for (int j = 1; j < 63; ++j)
            for (int i = 1; i < 63; ++i) {
                const double r = glm::length(glm::dvec3(i, j, k) - 31.5);
                if (r > 8.5 && r < 11.5)
                    shell.push_back(glm::dvec3(i, j, k) * 0.5);
            }
    int largest = 0, ones = 0;
    for (int cz = 0; cz < f.cells.z; ++cz)
        for (int cy = 0; cy < f.cells.y; ++cy)
            for (int cx = 0; cx < f.cells.x; ++cx) {
                const int steps = f.steps[std::size_t((cz * f.cells.y + cy) * f.cells.x + cx)];
                EXPECT_TRUE(steps == 1 || steps == 2 || steps == 4 || steps == 8) << steps;
                largest = std::max(largest, steps);
                ones += steps == 1;
                // A cell stepping over more than the base step: every point of it (voxels
                // 2c .. 2c + 1) is at least steps * base_step from every shell voxel that
                // passes the threshold.
                const glm::dvec3 lo = glm::dvec3(glm::ivec3(cx, cy, cz) * 2) * 0.5;
                const glm::dvec3 hi = lo + 0.5;
                for (const glm::dvec3& p : shell) {
                    const glm::dvec3 d = glm::max(glm::max(lo - p, p - hi), glm::dvec3(0.0));
                    const double r = glm::length(p / 0.5 - 31.5);
                    if (steps > 1 && r > 9.0 && r < 11.0) { // surely a feature
                        EXPECT_LE(steps * o.base_step, glm::length(d) + 1e-9);
                    }
                }
            }
    EXPECT_EQ(largest, 8); // the corners are far from the sphere
    EXPECT_GT(ones, 0);    // and the shell's own cells step one by one
}

TEST(Oracle, AHigherThresholdFindsFewerFeatures) {
    const Volume v = sphere();
    OracleOptions o;
    o.threshold = 0.01;
    const auto low = compute_oracle(
        v, glm::dmat4(1.0), [](double x) { return 0.3 * x; }, o);
    o.threshold = 0.3; // the shell's gradient is at most 0.15 sqrt(3) = 0.26: no feature
    const auto high = compute_oracle(
        v, glm::dmat4(1.0), [](double x) { return 0.3 * x; }, o);
    EXPECT_GT(low.features, 0u);
    EXPECT_EQ(high.features, 0u);
    // Steps of 8 need the opacity to change by at most a quarter of the threshold, and it
    // changes by 0.3 between neighbours across the surface: 1.25 lets every cell take them,
    // 0.3 not those by the shell.
    EXPECT_LT(*std::min_element(high.steps.begin(), high.steps.end()), 8);
    o.threshold = 1.25;
    for (std::uint8_t s : compute_oracle(
                              v, glm::dmat4(1.0), [](double x) { return 0.3 * x; }, o)
                              .steps)
        EXPECT_EQ(s, 8);
}

// A random case of the oracle's properties: a volume of a few Gaussian blobs of random size
// and height (odd trials uint8, for the oracle's table of every pair of values; even ones
// float), random spacing, base step and threshold, opacity = value^2, and its feature voxels
// found directly from the definition (central differences with clamped neighbours, magnitude
// per voxel) down to the level of the longest step, threshold * 2 / 8.
struct RandomCase {
    Volume volume;
    glm::dvec3 spacing{1.0};
    OracleOptions options;
    std::vector<glm::dvec4> features; // world position, gradient magnitude
};

RandomCase random_case(std::mt19937& random, int trial) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    RandomCase c;
    const glm::ivec3 dims(12 + int(random() % 14), 12 + int(random() % 14),
                          12 + int(random() % 14));
    c.spacing = glm::dvec3(0.5 + unit(random), 0.5 + unit(random), 0.5 + unit(random));
    std::vector<glm::dvec4> blobs;
    for (int b = 0; b < 4; ++b)
        blobs.push_back({unit(random) * dims.x, unit(random) * dims.y, unit(random) * dims.z,
                         1.5 + 4.0 * unit(random)});
    Volume& v = c.volume;
    v.dims = dims;
    std::vector<float> values;
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                double x = 0.0;
                for (const glm::dvec4& b : blobs)
                    x += std::exp(-glm::dot(glm::dvec3(i, j, k) - glm::dvec3(b),
                                            glm::dvec3(i, j, k) - glm::dvec3(b)) /
                                  (2.0 * b.w * b.w));
                values.push_back(float(std::min(x, 1.0)));
            }
    const bool bytes = trial % 2 == 1;
    if (bytes) {
        std::vector<std::uint8_t> raw;
        for (float& x : values) {
            raw.push_back(std::uint8_t(std::lround(x * 255.0)));
            x = float(raw.back()) / 255.0f;
        }
        v.values = VoxelData::owned(raw);
    } else {
        v.values = values;
    }
    v.compute_range();
    c.options.lmax = 3;
    c.options.base_step = 0.2 + 0.6 * unit(random);
    c.options.threshold = 0.005 + 0.05 * unit(random);
    auto at = [&](int i, int j, int k) {
        i = std::clamp(i, 0, dims.x - 1);
        j = std::clamp(j, 0, dims.y - 1);
        k = std::clamp(k, 0, dims.z - 1);
        const double x = values[std::size_t((k * dims.y + j) * dims.x + i)];
        return x * x;
    };
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                const glm::dvec3 g(at(i + 1, j, k) - at(i - 1, j, k),
                                   at(i, j + 1, k) - at(i, j - 1, k),
                                   at(i, j, k + 1) - at(i, j, k - 1));
                if (0.5 * glm::length(g) > c.options.threshold / 4.0)
                    c.features.push_back(
                        glm::dvec4(glm::dvec3(i, j, k) * c.spacing, 0.5 * glm::length(g)));
            }
    return c;
}

OracleField random_case_oracle(const RandomCase& c) {
    const double unit_value = c.volume.values.type() == VoxelType::U8 ? 255.0 : 1.0;
    const auto opacity = [&](double x) { return (x / unit_value) * (x / unit_value); };
    return compute_oracle(c.volume, glm::scale(glm::dmat4(1.0), c.spacing), opacity, c.options);
}

// Property: on random volumes, thresholds, spacings and base steps, no point of a cell the
// oracle lets a step of m > 1 base steps pass lies nearer than that step to a voxel whose
// opacity gradient passes threshold * 2 / m (m = 2: the threshold). So no sample next to a
// voxel above the threshold is skipped, and longer steps keep away from smaller changes.
TEST(Oracle, DataNeverSkipsASampleNextToAFeatureOnRandomVolumes) {
    std::mt19937 random(11);
    int skipping = 0; // cells stepping past one base step, over all trials
    for (int trial = 0; trial < 6; ++trial) {
        RandomCase rc = random_case(random, trial);
        rc.options.cell = 1 + trial % 3; // 1, 2 and 3 voxels a cell
        const OracleField f = random_case_oracle(rc);
        const OracleOptions& o = rc.options;
        ASSERT_FALSE(rc.features.empty()) << "trial " << trial;
        for (int cz = 0; cz < f.cells.z; ++cz)
            for (int cy = 0; cy < f.cells.y; ++cy)
                for (int cx = 0; cx < f.cells.x; ++cx) {
                    const int steps = f.steps[std::size_t((cz * f.cells.y + cy) * f.cells.x + cx)];
                    if (steps == 1)
                        continue;
                    ++skipping;
                    // The cell's share of the volume: index positions whose nearest voxel
                    // lies in it.
                    const glm::dvec3 c(cx, cy, cz);
                    const glm::dvec3 lo = (c * double(f.cell) - 0.5) * rc.spacing;
                    const glm::dvec3 hi = ((c + 1.0) * double(f.cell) - 0.5) * rc.spacing;
                    for (const glm::dvec4& feature : rc.features) {
                        if (feature.w <= o.threshold * 2.0 / double(steps))
                            continue;
                        const glm::dvec3 p(feature);
                        const glm::dvec3 d = glm::max(glm::max(lo - p, p - hi), glm::dvec3(0.0));
                        ASSERT_LE(steps * o.base_step, glm::length(d) + 1e-9)
                            << "trial " << trial << ", cell " << cx << " " << cy << " " << cz;
                    }
                }
    }
    EXPECT_GT(skipping, 100); // the property is not vacuous
}

// Property: the reach field read as the paired march reads it (trilinear interpolation over
// the cell centres, clamped at the faces, less reach_margin, rounded down, capped at 2^lmax)
// at random points never gives a step of L > 1 base steps that passes a voxel whose
// opacity gradient passes threshold * 2 / m, m the power of two at or above L: the rule of
// the cell oracle above, for any length.
TEST(Oracle, InterpolatedReachNeverStepsPastAFeatureOnRandomVolumes) {
    std::mt19937 random(23);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int skipping = 0, longest = 0; // points stepping past one base step; the longest step
    for (int trial = 0; trial < 6; ++trial) {
        RandomCase rc = random_case(random, trial);
        rc.options.cell = 1 + trial / 2 % 2; // 1 and 2 voxels a cell
        rc.options.reach = true;
        const OracleField f = random_case_oracle(rc);
        const OracleOptions& o = rc.options;
        ASSERT_EQ(f.reach.size(), f.steps.size());
        const double margin =
            reach_margin(f.cell, glm::scale(glm::dmat4(1.0), rc.spacing), o.base_step);
        auto reach_at = [&](glm::ivec3 c) {
            c = glm::clamp(c, glm::ivec3(0), f.cells - 1);
            return double(f.reach[std::size_t((c.z * f.cells.y + c.y) * f.cells.x + c.x)]);
        };
        const glm::dvec3 dims(rc.volume.dims);
        for (int n = 0; n < 4000; ++n) {
            const glm::dvec3 q =
                glm::dvec3(unit(random), unit(random), unit(random)) * dims - 0.5; // index
            // Cell centre c lies at index c * cell + (cell - 1) / 2.
            const glm::dvec3 x = glm::clamp((q - 0.5 * double(f.cell - 1)) / double(f.cell),
                                            glm::dvec3(0.0), glm::dvec3(f.cells - 1));
            const glm::ivec3 base(glm::floor(x));
            const glm::dvec3 t = x - glm::dvec3(base);
            double interpolated = 0.0;
            for (int corner = 0; corner < 8; ++corner) {
                const glm::ivec3 d(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
                const glm::dvec3 w = glm::mix(1.0 - t, t, glm::dvec3(d));
                interpolated += w.x * w.y * w.z * reach_at(base + d);
            }
            const int steps = std::clamp(int(std::floor(interpolated - margin)), 1, 1 << o.lmax);
            if (steps == 1)
                continue;
            ++skipping;
            longest = std::max(longest, steps);
            const double level = o.threshold * 2.0 / double(std::bit_ceil(unsigned(steps)));
            const glm::dvec3 p = q * rc.spacing;
            for (const glm::dvec4& feature : rc.features) {
                if (feature.w > level) {
                    ASSERT_LE(steps * o.base_step, glm::distance(glm::dvec3(feature), p) + 1e-9)
                        << "trial " << trial << ", index " << q.x << " " << q.y << " " << q.z;
                }
            }
        }
    }
    EXPECT_GT(skipping, 1000); // the property is not vacuous
    EXPECT_EQ(longest, 8);     // and reaches the longest steps
}

TEST(OpacitySpan, MatchesBruteForce) {
    std::mt19937 random(3);
    std::vector<float> opacity(300);
    for (float& o : opacity)
        o = float(random() % 1000) / 1000.0f;
    const OpacitySpan span(opacity);
    for (int n = 0; n < 2000; ++n) {
        const std::size_t a = random() % 300, b = random() % 300;
        const auto [lo, hi] = std::minmax_element(opacity.begin() + long(std::min(a, b)),
                                                  opacity.begin() + long(std::max(a, b)) + 1);
        EXPECT_FLOAT_EQ(span.variation(a, b), *hi - *lo) << a << " " << b;
    }
}

// A label map: two transparent labels (0 and 255) meeting on a plane, under a transfer
// function with an opaque band at the values in between, which the trilinear field passes
// through there. The voxels' opacities are all 0, so the paper's gradient test finds no
// feature; the edge test does, for uint8 (exact table ranges) and float (sampled) voxels.
TEST(Oracle, DataFindsABandBetweenTwoTransparentLabels) {
    auto band = [](double x) { return std::abs(x - 85.0) < 5.0 ? 0.9 : 0.0; };
    for (bool floats : {false, true}) {
        Volume v;
        v.dims = {32, 32, 32};
        std::vector<std::uint8_t> labels;
        for (int k = 0; k < 32; ++k)
            for (int j = 0; j < 32; ++j)
                for (int i = 0; i < 32; ++i)
                    labels.push_back(i < 16 ? 0 : 255);
        if (floats)
            v.values = std::vector<float>(labels.begin(), labels.end());
        else
            v.values = VoxelData::owned(labels);
        v.compute_range();
        const OracleField f = compute_oracle(v, glm::dmat4(1.0), band, {});
        EXPECT_GT(f.features, 0u) << (floats ? "float" : "uint8");
        // The cells at the plane step one by one; those far from it take long steps.
        EXPECT_EQ(f.steps[std::size_t((16 * 32 + 16) * 32 + 16)], 1);
        EXPECT_EQ(f.steps[std::size_t((16 * 32 + 16) * 32 + 0)], 8);
    }
}

} // namespace
} // namespace volfuse::sampling
