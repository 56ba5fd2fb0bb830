// TransferFunction: the baked table, the alpha -> sigma formula, interpolation,
// any_extinction's conservative bound, and rejection of invalid control points.
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>

#include <volfuse/transfer_function.hpp>

namespace volfuse {
namespace {

constexpr int kN = TransferFunction::kTableSize;

double entry_s(int k) {
    return double(k) / double(kN - 1);
}

TEST(TransferFunction, TableEndpointsHoldTheEndPoints) {
    // Points inside (0, 1): the end values hold outside them.
    const TransferFunction tf({{0.25, {0.1, 0.2, 0.3, 0.5}}, {0.75, {0.9, 0.8, 0.7, 0.25}}}, 1.0);
    ASSERT_EQ(tf.table().size(), std::size_t(kN));
    const glm::dvec4 first = tf.table().front(), last = tf.table().back();
    EXPECT_DOUBLE_EQ(first.r, 0.1);
    EXPECT_DOUBLE_EQ(first.g, 0.2);
    EXPECT_DOUBLE_EQ(first.b, 0.3);
    EXPECT_NEAR(first.a, std::log(2.0), 1e-12); // alpha 0.5 -> sigma ln 2
    EXPECT_DOUBLE_EQ(last.r, 0.9);
    EXPECT_NEAR(last.a, -std::log(0.75), 1e-12);
    // Below the first point the table is flat.
    EXPECT_EQ(tf.table()[100], first);
}

TEST(TransferFunction, SigmaIsMinusLogOfOneMinusAlphaOverOpacityUnit) {
    const double unit = 2.5;
    const TransferFunction tf({{0.0, {0, 0, 0, 0}}, {1.0, {1, 1, 1, 0.8}}}, unit);
    EXPECT_DOUBLE_EQ(tf.opacity_unit(), unit);
    for (int k : {0, 1, 1000, 2047, 3000, kN - 1}) {
        const double alpha = 0.8 * entry_s(k); // linear between the two points
        EXPECT_NEAR(tf.table()[k].a, -std::log(1.0 - alpha) / unit, 1e-12) << "entry " << k;
        EXPECT_NEAR(tf.table()[k].r, entry_s(k), 1e-12);
    }
    // A slab opacity_unit thick has opacity alpha: exp(-sigma * unit) = 1 - alpha.
    EXPECT_NEAR(1.0 - std::exp(-tf.sample(0.5).a * unit), 0.4, 1e-6);
}

TEST(TransferFunction, AlphaOneIsClampedToMaxAlpha) {
    const TransferFunction tf({{0.0, {1, 1, 1, 1}}}, 1.0);
    const double expected = -std::log(1.0 - TransferFunction::kMaxAlpha);
    EXPECT_NEAR(tf.table()[0].a, expected, 1e-9);
    EXPECT_TRUE(std::isfinite(tf.table()[0].a));
    EXPECT_NEAR(expected, 13.8155, 1e-4); // -ln(1e-6)
}

TEST(TransferFunction, SampleInterpolatesLinearlyBetweenEntries) {
    // alpha is piecewise linear in s, so sigma is not: halfway between two entries the
    // sample is the mean of the entries' sigma, not sigma of the mean alpha.
    const TransferFunction tf({{0.0, {0, 0, 0, 0}}, {1.0, {1, 0.5, 0.25, 0.9}}}, 1.0);
    const int k = 2900;
    const double s = (entry_s(k) + entry_s(k + 1)) / 2.0;
    const glm::dvec4 v = tf.sample(s);
    const glm::dvec4 mean = (tf.table()[k] + tf.table()[k + 1]) * 0.5;
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(v[c], mean[c], 1e-12) << "component " << c;
    const double quarter = entry_s(k) + 0.25 / double(kN - 1);
    EXPECT_NEAR(tf.sample(quarter).a, 0.75 * tf.table()[k].a + 0.25 * tf.table()[k + 1].a, 1e-12);
    // At an entry the sample is the entry; outside [0, 1] it is clamped.
    EXPECT_EQ(tf.sample(entry_s(k)), tf.table()[k]);
    EXPECT_EQ(tf.sample(-3.0), tf.table().front());
    EXPECT_EQ(tf.sample(7.0), tf.table().back());
    EXPECT_EQ(tf.sample(std::numeric_limits<double>::quiet_NaN()), tf.table().front());
}

TEST(TransferFunction, PointsAreSortedAndEqualPositionsMakeAStep) {
    const TransferFunction tf(
        {{1.0, {1, 1, 1, 1}}, {0.5, {0, 1, 0, 0.5}}, {0.5, {1, 0, 0, 0.2}}, {0.0, {0, 0, 0, 0}}},
        1.0);
    ASSERT_EQ(tf.points().size(), 4u);
    EXPECT_DOUBLE_EQ(tf.points()[0].s, 0.0);
    EXPECT_DOUBLE_EQ(tf.points()[3].s, 1.0);
    // The sort is stable: of the two points at 0.5 the green one (given first) comes first,
    // and the red one holds from 0.5 on.
    EXPECT_DOUBLE_EQ(tf.points()[1].rgba.g, 1.0);
    const glm::dvec4 below = tf.sample(entry_s(2046)); // s just under 0.5
    const glm::dvec4 above = tf.sample(entry_s(2048)); // s just over 0.5
    EXPECT_GT(below.g, 0.99);
    EXPECT_GT(above.r, 0.99);
}

TEST(TransferFunction, AnyExtinctionCoversEveryEntryInterpolationTouches) {
    // One spike of alpha at a single table entry (k = 2000), zero elsewhere.
    const double w = 1.0 / double(kN - 1);
    const int spike = 2000;
    const TransferFunction tf({{entry_s(spike) - w, {1, 1, 1, 0}},
                               {entry_s(spike), {1, 1, 1, 0.5}},
                               {entry_s(spike) + w, {1, 1, 1, 0}}},
                              1.0);
    EXPECT_NEAR(tf.table()[spike].a, std::log(2.0), 1e-9);
    EXPECT_NEAR(tf.table()[spike - 1].a, 0.0, 1e-9);
    // An interval strictly between entries spike-1 and spike still interpolates toward
    // the spike, so it must count.
    EXPECT_TRUE(tf.any_extinction(entry_s(spike - 1) + 0.1 * w, entry_s(spike - 1) + 0.2 * w));
    // The same from the other side, with the arguments in either order.
    EXPECT_TRUE(tf.any_extinction(entry_s(spike) + 0.9 * w, entry_s(spike) + 0.5 * w));
    // Intervals whose interpolation never reaches the spike's neighbourhood see nothing
    // (entries spike -+ 1 may hold rounding-sized sigma).
    EXPECT_FALSE(tf.any_extinction(0.0, entry_s(spike - 3)));
    EXPECT_FALSE(tf.any_extinction(entry_s(spike + 3), 1.0));
    EXPECT_FALSE(tf.any_extinction(-1.0, -0.5)); // clamped to s = 0
    // Never false where a sample in the interval has extinction.
    for (double f = 0.0; f <= 1.0; f += 0.125) {
        const double s = entry_s(spike - 1) + f * 2.0 * w;
        if (tf.sample(s).a > 0.0) {
            EXPECT_TRUE(tf.any_extinction(entry_s(spike - 1), s)) << f;
        }
    }
    // A transfer function with no opacity anywhere has none.
    const TransferFunction clear({{0.0, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 0}}}, 1.0);
    EXPECT_FALSE(clear.any_extinction(0.0, 1.0));
}

TEST(TransferFunction, DefaultIsTheGrayscalePreset) {
    const TransferFunction def;
    const TransferFunction gray = TransferFunction::preset("grayscale");
    EXPECT_EQ(def.table(), gray.table());
    EXPECT_DOUBLE_EQ(def.opacity_unit(), 1.0);
}

TEST(TransferFunction, InvalidPointsThrow) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(TransferFunction({}, 1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{-0.1, {0, 0, 0, 0}}}, 1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{1.1, {0, 0, 0, 0}}}, 1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{nan, {0, 0, 0, 0}}}, 1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{0.5, {1.5, 0, 0, 0}}}, 1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{0.5, {0, 0, 0, -0.01}}}, 1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{0.5, {0, nan, 0, 0}}}, 1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{0.5, {0, 0, 0, 0}}}, 0.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{0.5, {0, 0, 0, 0}}}, -1.0), std::invalid_argument);
    EXPECT_THROW(TransferFunction({{0.5, {0, 0, 0, 0}}}, nan), std::invalid_argument);
    // The message names the offending point and component.
    try {
        TransferFunction({{0.0, {0, 0, 0, 0}}, {0.5, {0, 0, 2.0, 0}}}, 1.0);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("point 1"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("component b"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace volfuse
