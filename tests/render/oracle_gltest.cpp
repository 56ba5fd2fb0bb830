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
#include <cstdint>
#include <gtest/gtest.h>
#include <memory>
#include <vector>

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
    EXPECT_LT(data.stats.samples, none.stats.samples * 85 / 100); // measured: 62 %, 59 % bricked
    EXPECT_GT(data.stats.oracle_ms, 0.0);
    const std::string label = "oracle-data-" + std::to_string(GetParam());
    EXPECT_TRUE(images_match(label + "-none", none.image, reference.image, kReference));
    EXPECT_TRUE(images_match(label, data.image, reference.image, kReference));
}

// The paired march of integer data: the plateau as uint8 (in a 16-bit texture on llvmpipe,
// RG16 paired; the float plateau above pairs as RG32F), whole, so the march reads its texels
// and the oracle's reach field in one fetch.
TEST(PairedOracle, MarchOfIntegerDataMatchesTheReference) {
    Scene scene = plateau_scene(0);
    SceneVolume& sv = scene.volumes[0];
    auto bytes = std::make_shared<Volume>(*sv.volume);
    std::vector<std::uint8_t> raw;
    sv.volume->values.visit([&](auto voxels) {
        for (const auto x : voxels)
            raw.push_back(std::uint8_t(std::lround(double(x) * 255.0)));
    });
    bytes->values = VoxelData::owned(std::move(raw));
    bytes->compute_range();
    sv.volume = bytes;
    sv.window_hi = 255.0;
    const Frame none = render("raycast", scene);
    scene.render.oracle = OracleMode::Data;
    const Frame data = render("raycast", scene);
    const Frame reference = render("reference", scene);
    EXPECT_LT(data.stats.samples, none.stats.samples * 85 / 100);
    EXPECT_TRUE(images_match("oracle-paired-uint8", data.image, reference.image, kReference));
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

// A 40^3 cube of one value (a constant opacity), seen orthographically straight along z, so
// that every ray crosses the whole depth range of the box.
Scene constant_cube_scene(int brick_size) {
    auto v = std::make_shared<Volume>();
    v->dims = {40, 40, 40};
    v->values = std::vector<float>(40 * 40 * 40, 0.8f);
    v->compute_range();
    v->source = "procedural:constant";
    Scene scene = test_scene({centred_volume(v, {0, 1, 0}, 0.0, {0.8, 0.5, 0.2}, 0.05)},
                             Projection::Orthographic);
    scene.camera.eye = {0.0, 0.0, 100.0};
    scene.camera.height = 60.0;
    scene.width = scene.height = 64;
    scene.render.brick_size = brick_size;
    return scene;
}

TEST_P(Oracle, DepthStepsGrowFromTheFrontAndKeepAConstantMedium) {
    // The box's depth ramps from one base step in its front eighth to eight in its back
    // eighth. Each ray crosses the 40 voxels in 80 steps of 0.5; step j (from the front)
    // starts a group of m = 1 + floor((j + 0.5) / 10) steps: 10 groups of 1, 5 of 2, 4 of 3,
    // 2 each of 4, 5, 6 and 7, and one of 8 cut to 4 at the back: 28 samples a ray, 0.35 of
    // the steps (the continuous ramp: (1/8) sum_{m=1..8} 1/m = 0.340). One sample a ray
    // more or less for float rounding where a group ends on an eighth's edge. In a medium
    // of one opacity an m-step sample (its step table opacity-corrected for m steps) is
    // exactly m single steps, so the image is the same.
    Scene scene = constant_cube_scene(GetParam());
    const Frame none = render("raycast", scene);
    scene.render.oracle = OracleMode::Depth;
    const Frame depth = render("raycast", scene);
    const double ratio = double(depth.stats.samples) / double(none.stats.samples);
    std::cout << "[oracle] depth, bricks " << GetParam() << ": " << depth.stats.samples
              << " samples of " << none.stats.samples << " (" << ratio << ")\n";
    EXPECT_NEAR(ratio, 28.0 / 80.0, 1.01 / 80.0);
    EXPECT_EQ(depth.stats.oracle_ms, 0.0); // nothing computed from the data
    EXPECT_TRUE(
        images_match("oracle-depth-" + std::to_string(GetParam()), depth.image, none.image, kSame));
}

TEST_P(Oracle, DepthStepsMatchTheReferenceWhereTheyCrossARamp) {
    // The plateau ball's 3-voxel ramp is stepped over by up to 8 steps (4 mm) at its back,
    // where the front of the ball has already taken most of the light: kReference still holds.
    Scene scene = plateau_scene(GetParam());
    const Frame none = render("raycast", scene);
    scene.render.oracle = OracleMode::Depth;
    const Frame depth = render("raycast", scene);
    const Frame reference = render("reference", scene);
    EXPECT_LT(depth.stats.samples, none.stats.samples / 2);
    EXPECT_TRUE(images_match("oracle-depth-plateau-" + std::to_string(GetParam()), depth.image,
                             reference.image, kReference));
}

// 0: the volume whole; 16: bricks of 16, marched by per-brick segments.
INSTANTIATE_TEST_SUITE_P(, Oracle, ::testing::Values(0, 16));

} // namespace
} // namespace volfuse::testing
