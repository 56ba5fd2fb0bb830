// The named presets exist, are valid tables, and highlight what their comments say.
#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

#include <volfuse/transfer_function.hpp>

namespace volfuse {
namespace {

double alpha_at(const TransferFunction& tf, double s) {
    return 1.0 - std::exp(-tf.sample(s).a * tf.opacity_unit());
}
// s for a CT value under the presets' assumed window HU [-1000, 2000].
double hu(double value) {
    return (value + 1000.0) / 3000.0;
}

TEST(Presets, AllDocumentedPresetsExistAndAreValid) {
    const std::vector<std::string> expected = {"ct-bone", "ct-soft-tissue", "mri-brain",
                                               "grayscale", "viridis"};
    EXPECT_EQ(TransferFunction::preset_names(), expected);
    for (const std::string& name : expected) {
        const TransferFunction tf = TransferFunction::preset(name, 2.0);
        EXPECT_DOUBLE_EQ(tf.opacity_unit(), 2.0) << name;
        ASSERT_EQ(tf.table().size(), std::size_t(TransferFunction::kTableSize)) << name;
        double max_sigma = 0.0;
        for (const glm::dvec4& e : tf.table()) {
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(e[c], 0.0) << name;
                EXPECT_LE(e[c], 1.0) << name;
            }
            EXPECT_GE(e.a, 0.0) << name;
            EXPECT_TRUE(std::isfinite(e.a)) << name;
            max_sigma = std::max(max_sigma, e.a);
        }
        EXPECT_GT(max_sigma, 0.0) << name << " shows nothing";
        EXPECT_EQ(tf.table().front().a, 0.0) << name << ": s = 0 (air, background) must be empty";
    }
}

TEST(Presets, UnknownNameThrowsAndNamesTheKnownOnes) {
    try {
        TransferFunction::preset("bone");
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("\"bone\""), std::string::npos) << what;
        EXPECT_NE(what.find("ct-bone"), std::string::npos) << what;
        EXPECT_NE(what.find("viridis"), std::string::npos) << what;
    }
}

TEST(Presets, CtBoneShowsBoneNotSoftTissue) {
    const TransferFunction tf = TransferFunction::preset("ct-bone");
    EXPECT_EQ(alpha_at(tf, hu(-100)), 0.0); // fat
    EXPECT_EQ(alpha_at(tf, hu(60)), 0.0);   // muscle
    EXPECT_GT(alpha_at(tf, hu(1200)), 0.5); // cortical bone
    EXPECT_GT(alpha_at(tf, hu(1200)), alpha_at(tf, hu(400)));
}

TEST(Presets, CtSoftTissueShowsMuscleAboveWaterAndAir) {
    const TransferFunction tf = TransferFunction::preset("ct-soft-tissue");
    EXPECT_EQ(alpha_at(tf, hu(-800)), 0.0); // lung
    EXPECT_GT(alpha_at(tf, hu(60)), 0.05);  // muscle visible
    EXPECT_LT(alpha_at(tf, hu(60)), 0.5);   // and semi-transparent
    EXPECT_GT(alpha_at(tf, hu(60)), alpha_at(tf, hu(0)));
    EXPECT_GT(tf.sample(hu(60)).r, tf.sample(hu(60)).g); // red
}

TEST(Presets, MriBrainShowsWhiteMatterNotBackgroundOrScalpFat) {
    // Colin27 T1 (uint8, window 0..255): background 0, white matter ~110, fat ~200.
    const TransferFunction tf = TransferFunction::preset("mri-brain");
    EXPECT_EQ(alpha_at(tf, 0.0), 0.0);
    EXPECT_EQ(alpha_at(tf, 30.0 / 255.0), 0.0); // CSF
    EXPECT_GT(alpha_at(tf, 110.0 / 255.0), 0.02);
    EXPECT_LT(alpha_at(tf, 110.0 / 255.0), 0.2);                        // semi-transparent
    EXPECT_GT(alpha_at(tf, 110.0 / 255.0), alpha_at(tf, 80.0 / 255.0)); // WM over GM
    EXPECT_EQ(alpha_at(tf, 200.0 / 255.0), 0.0);
}

TEST(Presets, ViridisHasTheViridisEndsAndAnOpacityRamp) {
    const TransferFunction tf = TransferFunction::preset("viridis");
    const glm::dvec4 lo = tf.sample(0.0), hi = tf.sample(1.0), mid = tf.sample(0.5);
    // matplotlib's viridis: #440154 at 0, #FDE725 at 1, a teal (#21918C-ish) at 0.5.
    EXPECT_NEAR(lo.r, 68.0 / 255.0, 1e-9);
    EXPECT_NEAR(lo.g, 1.0 / 255.0, 1e-9);
    EXPECT_NEAR(lo.b, 84.0 / 255.0, 1e-9);
    EXPECT_NEAR(hi.r, 253.0 / 255.0, 1e-9);
    EXPECT_NEAR(hi.g, 231.0 / 255.0, 1e-9);
    EXPECT_NEAR(hi.b, 37.0 / 255.0, 1e-9);
    EXPECT_GT(mid.g, mid.r);
    EXPECT_GT(mid.b, mid.r);
    EXPECT_NEAR(alpha_at(tf, 1.0), 0.5, 1e-9);
    EXPECT_NEAR(alpha_at(tf, 0.5), 0.25, 1e-6); // sigma interpolated between entries
}

TEST(Presets, GrayscaleIsTheIdentityRamp) {
    const TransferFunction tf = TransferFunction::preset("grayscale");
    for (double s : {0.0, 0.25, 0.5, 0.75}) {
        const glm::dvec4 v = tf.sample(s);
        EXPECT_NEAR(v.r, s, 1e-9);
        EXPECT_NEAR(v.g, s, 1e-9);
        EXPECT_NEAR(v.b, s, 1e-9);
        EXPECT_NEAR(alpha_at(tf, s), s, 1e-6); // sigma interpolated between entries
    }
}

} // namespace
} // namespace volfuse
