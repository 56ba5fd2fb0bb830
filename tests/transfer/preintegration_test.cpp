// Pre-integration tables against direct numerical integration of the same segment,
// closed forms for constant transfer functions, the table layout and the argument checks.
#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

#include <volfuse/transfer_function.hpp>

#include "transfer/preintegration.hpp"

namespace volfuse {
namespace {

// The segment by brute force: `steps` equal sub-steps, each evaluated at its midpoint and
// composited with its exact attenuation 1 - exp(-sigma h). Converged to better than 1e-6
// for the TFs below at 20000 steps (checked against 160000 steps when this was written).
glm::dvec4 direct_integral(const TransferFunction& tf, double s_front, double s_back, double length,
                           int steps = 20000) {
    glm::dvec3 colour(0.0);
    double transmittance = 1.0;
    const double h = length / steps;
    for (int q = 0; q < steps; ++q) {
        const double s = s_front + (s_back - s_front) * (q + 0.5) / steps;
        const glm::dvec4 v = tf.sample(s);
        const double alpha = -std::expm1(-v.a * h);
        colour += transmittance * alpha * glm::dvec3(v);
        transmittance *= 1.0 - alpha;
    }
    return glm::dvec4(colour, 1.0 - transmittance);
}

double max_abs_difference(const glm::dvec4& a, const glm::dvec4& b) {
    double m = 0.0;
    for (int c = 0; c < 4; ++c)
        m = std::max(m, std::abs(a[c] - b[c]));
    return m;
}

// Largest difference over a 9 x 9 table (every pair of s in steps of 1/8, both orders).
double worst_table_error(const TransferFunction& tf, double length) {
    const PreintegrationTable table = build_preintegration_table(tf, length, 9);
    double worst = 0.0;
    for (int back = 0; back < 9; ++back)
        for (int front = 0; front < 9; ++front)
            worst = std::max(
                worst, max_abs_difference(table.at(front, back),
                                          direct_integral(tf, front / 8.0, back / 8.0, length)));
    return worst;
}

TEST(Preintegration, PresetTablesMatchDirectIntegration) {
    // The method is exact where a part's colour is linear in optical depth; what is left
    // comes from the colour's kinks inside parts. Measured worst error over these cases
    // when this was written: 4.1e-5 (ct-soft-tissue, 8 world units). 1e-4 is 1/39 of one
    // 8-bit output level.
    for (const std::string& name : TransferFunction::preset_names()) {
        const TransferFunction tf = TransferFunction::preset(name);
        for (double length : {0.25, 2.0, 8.0}) {
            const double error = worst_table_error(tf, length);
            EXPECT_LT(error, 1e-4) << name << ", length " << length;
        }
    }
}

TEST(Preintegration, SharpSpikeMatchesDirectIntegration) {
    // An opaque spike 0.02 wide in s whose colour jumps red -> cyan -> blue: the hardest
    // case for the linear-in-depth colour model. Measured worst error: 2.9e-4; 1e-3 is a
    // quarter of one 8-bit level.
    const TransferFunction tf(
        {{0.00, {0, 0, 0, 0}}, {0.49, {1, 0, 0, 0}}, {0.50, {0, 1, 1, 1}}, {0.51, {0, 0, 1, 0}}},
        1.0);
    for (double length : {0.25, 2.0, 8.0})
        EXPECT_LT(worst_table_error(tf, length), 1e-3) << "length " << length;
}

TEST(Preintegration, ConstantTransferFunctionHasTheSlabClosedForm) {
    // sigma and c constant: alpha = 1 - exp(-sigma d) and rgb = c alpha for any s pair.
    const glm::dvec3 c(0.2, 0.5, 0.9);
    const TransferFunction tf({{0.0, glm::dvec4(c, 0.3)}}, 1.0);
    const double sigma = -std::log(0.7);
    const SegmentIntegrator integrator(tf);
    for (double length : {0.0, 0.1, 1.0, 30.0}) {
        const double alpha = 1.0 - std::exp(-sigma * length);
        for (auto [sf, sb] : {std::pair{0.0, 1.0}, {0.7, 0.2}, {0.4, 0.4}, {0.3, 0.3 + 1e-12}}) {
            const glm::dvec4 v = integrator.integrate(sf, sb, length);
            EXPECT_NEAR(v.a, alpha, 1e-12) << sf << " -> " << sb << ", length " << length;
            // Light behind transmittance 1e-9 is not integrated: colour may fall short by that.
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(v[k], c[k] * alpha, 1e-9);
        }
    }
}

TEST(Preintegration, OrderMattersForColourNotForAlpha) {
    // Red at s = 0, blue at s = 1, both opaque: the front colour dominates.
    const TransferFunction tf({{0.0, {1, 0, 0, 0.9}}, {1.0, {0, 0, 1, 0.9}}}, 1.0);
    const PreintegrationTable table = build_preintegration_table(tf, 10.0, 16);
    const glm::dvec4 red_first = table.at(0, 15), blue_first = table.at(15, 0);
    EXPECT_NEAR(red_first.a, blue_first.a, 1e-12);
    EXPECT_GT(red_first.r, 0.8);
    EXPECT_GT(blue_first.b, 0.8);
    EXPECT_NEAR(red_first.r, blue_first.b, 1e-9); // mirror images
    // The table holds integrate() at s = index / (N - 1), with `back` as the row.
    const SegmentIntegrator integrator(tf);
    const glm::dvec4 v = integrator.integrate(3.0 / 15.0, 11.0 / 15.0, 10.0);
    EXPECT_EQ(table.rgba[11 * 16 + 3], v);
    EXPECT_EQ(table.at(3, 11), v);
}

TEST(Preintegration, TablesForDoublingLengths) {
    const std::vector<double> lengths = doubling_lengths(0.5, 3);
    ASSERT_EQ(lengths, (std::vector<double>{0.5, 1.0, 2.0, 4.0}));
    const TransferFunction tf = TransferFunction::preset("ct-bone");
    const std::vector<PreintegrationTable> tables = build_preintegration_tables(tf, lengths, 32);
    ASSERT_EQ(tables.size(), 4u);
    const SegmentIntegrator integrator(tf);
    for (std::size_t l = 0; l < tables.size(); ++l) {
        EXPECT_EQ(tables[l].size, 32);
        EXPECT_DOUBLE_EQ(tables[l].length, lengths[l]);
        ASSERT_EQ(tables[l].rgba.size(), 32u * 32u);
        EXPECT_EQ(tables[l].at(20, 25), integrator.integrate(20.0 / 31.0, 25.0 / 31.0, lengths[l]));
    }
    // Two segments of length d composited equal one of length 2d with the same s ramp.
    const glm::dvec4 half1 = integrator.integrate(0.5, 0.6, 1.0);
    const glm::dvec4 half2 = integrator.integrate(0.6, 0.7, 1.0);
    const glm::dvec4 whole = integrator.integrate(0.5, 0.7, 2.0);
    const glm::dvec4 composited = half1 + (1.0 - half1.a) * half2;
    EXPECT_LT(max_abs_difference(composited, whole), 1e-5);
}

TEST(Preintegration, InvalidArgumentsThrow) {
    const TransferFunction tf;
    EXPECT_THROW(build_preintegration_table(tf, 1.0, 1), std::invalid_argument);
    EXPECT_THROW(build_preintegration_table(tf, -1.0, 16), std::invalid_argument);
    EXPECT_THROW(build_preintegration_table(tf, std::nan(""), 16), std::invalid_argument);
    EXPECT_THROW(build_preintegration_tables(tf, {1.0, INFINITY}, 16), std::invalid_argument);
}

} // namespace
} // namespace volfuse
