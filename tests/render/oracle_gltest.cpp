// The sampling-distance oracle driving the raycaster's steps (render.oracle): the minimum
// oracle changes nothing; the data oracle takes fewer samples through a plateau of constant
// opacity and still matches the CPU reference, whole and bricked. Pre-integrated segments
// (transfer_function.preintegrated) match the reference, alone and with the oracle, and at a
// coarse step come closer to it than point samples.
//
// Tolerances: kSame is the seam bound of brick_gltest.cpp (the same texels in another
// order of fetches: float rounding only); kReference is raycast_gltest.cpp's bound against
// the reference (40 dB, 2 % of pixels over 4/255), which the oracle's longer steps must
// keep: it steps only where the opacity is constant, where one sample stands exactly for
// the whole step.
#include <cmath>
#include <gtest/gtest.h>

#include <volfuse/volume.hpp>

#include "scenes.hpp"
#include "testing.hpp"

namespace volfuse::testing {
namespace {

constexpr ImageTolerance kSame{50.0, 0.0, 2.0 / 255.0};
constexpr ImageTolerance kReference{40.0, 0.02, 4.0 / 255.0};

class Oracle : public ::testing::TestWithParam<int> {};

TEST_P(Oracle, MinimumChangesNothing) {
    Scene scene = plateau_scene(GetParam());
    const Frame none = render("raycast", scene);
    scene.render.oracle = OracleMode::Minimum;
    const Frame minimum = render("raycast", scene);
    EXPECT_EQ(minimum.stats.samples, none.stats.samples);
    EXPECT_TRUE(images_match("oracle-minimum-" + std::to_string(GetParam()), minimum.image,
                             none.image, kSame));
}

TEST_P(Oracle, DataStepsThroughThePlateauAndMatchesTheReference) {
    Scene scene = plateau_scene(GetParam());
    const Frame none = render("raycast", scene);
    scene.render.oracle = OracleMode::Data;
    const Frame data = render("raycast", scene);
    const Frame reference = render("reference", scene);
    std::cout << "[oracle] bricks " << GetParam() << ": " << data.stats.samples << " samples of "
              << none.stats.samples << ", oracle " << data.stats.oracle_ms << " ms\n";
    EXPECT_LT(data.stats.samples, none.stats.samples * 85 / 100); // measured: 55 %
    EXPECT_GT(data.stats.oracle_ms, 0.0);
    const std::string label = "oracle-data-" + std::to_string(GetParam());
    EXPECT_TRUE(images_match(label + "-none", none.image, reference.image, kReference));
    EXPECT_TRUE(images_match(label, data.image, reference.image, kReference));
}

TEST_P(Oracle, PreintegratedSegmentsMatchTheReference) {
    Scene scene = plateau_scene(GetParam());
    scene.volumes[0].preintegrated = true;
    const Frame reference = render("reference", scene);
    const Frame segments = render("raycast", scene);
    EXPECT_GT(segments.stats.preintegration_ms, 0.0);
    scene.render.oracle = OracleMode::Data;
    const Frame both = render("raycast", scene);
    EXPECT_LT(both.stats.samples, segments.stats.samples * 85 / 100);
    const std::string label = "preintegrated-" + std::to_string(GetParam());
    EXPECT_TRUE(images_match(label, segments.image, reference.image, kReference));
    EXPECT_TRUE(images_match(label + "-oracle", both.image, reference.image, kReference));
}

TEST_P(Oracle, PreintegrationBeatsPointSamplesAtACoarseStep) {
    // A step of 2 voxels passes over the thin band between samples, the segments integrate
    // it.
    Scene scene = thin_band_scene(GetParam());
    const Frame reference = render("reference", scene); // exact, whatever the step
    scene.render.step = 2.0;
    const Frame points = render("raycast", scene);
    scene.volumes[0].preintegrated = true;
    const Frame segments = render("raycast", scene);
    const double points_db = compare_images(points.image, reference.image).psnr_db;
    const double segments_db = compare_images(segments.image, reference.image).psnr_db;
    std::cout << "[preintegration] bricks " << GetParam() << ", step 2: points " << points_db
              << " dB, segments " << segments_db << " dB against the reference\n";
    EXPECT_GT(segments_db, points_db + 3.0);
}

// 0: the volume whole; 16: bricks of 16, marched by per-brick segments.
INSTANTIATE_TEST_SUITE_P(, Oracle, ::testing::Values(0, 16));

} // namespace
} // namespace volfuse::testing
