// The adaptive renderer (seed 000) against the CPU reference and against itself: plain
// pre-integrated slicing (render.adaptive.lmax 0) matches the reference; the minimum oracle,
// which takes every sample plain slicing takes and more, matches plain slicing to >= 45 dB
// (the bound: the same integral, only the pyramid's extra coarse samples and float
// order differ); the data oracle skips samples and still matches the reference. Whole and
// bricked volumes, perspective and orthographic, with a clip plane.
//
// Tolerances: kReference is raycast_gltest.cpp's bound against the reference (40 dB, 2 % of
// pixels over 4/255): the slices sample each ray at base-step intervals like the raycaster,
// and pre-integration integrates each segment between them exactly for data linear along
// it. kSameIntegral: 45 dB, no pixel bound (the issue's).
#include <gtest/gtest.h>

#include <volfuse/error.hpp>
#include <volfuse/renderer.hpp>

#include "scenes.hpp"
#include "testing.hpp"

namespace volfuse::testing {
namespace {

constexpr ImageTolerance kReference{40.0, 0.02, 4.0 / 255.0};
constexpr ImageTolerance kSameIntegral{45.0, 1.0, 1.0};

struct Case {
    int brick_size; // 0: whole; 16: bricks of 16 through the page table
    Projection projection;
};

std::string label(const std::string& name, const Case& c) {
    return "adaptive-" + name + "-" + std::to_string(c.brick_size) +
           (c.projection == Projection::Perspective ? "-persp" : "-ortho");
}

// Blobs in empty space, rotated and anisotropic: room for the oracle to skip.
Scene blob_scene(const Case& c, int lmax, OracleMode oracle) {
    Scene scene = test_scene({centred_volume(blob_volume({40, 36, 28}, {1.0, 1.2, 1.5}, 3),
                                             {1, 2, 0}, 25.0, {1.0, 0.6, 0.3}, 0.3)},
                             c.projection);
    scene.render.brick_size = c.brick_size;
    scene.render.adaptive_lmax = lmax;
    scene.render.oracle = oracle;
    return scene;
}

class Adaptive : public ::testing::TestWithParam<Case> {};

TEST_P(Adaptive, PlainSlicingMatchesTheReference) {
    const Scene scene = blob_scene(GetParam(), 0, OracleMode::None);
    const Frame plain = render("adaptive", scene);
    const Frame reference = render("reference", scene);
    // Every pixel-level work item of plain slicing is one sample, and nothing is synthesised.
    EXPECT_GT(plain.stats.samples, 0u);
    EXPECT_EQ(plain.stats.fragments, plain.stats.samples);
    EXPECT_EQ(plain.stats.syntheses, 0u);
    EXPECT_GT(plain.stats.preintegration_ms, 0.0);
    EXPECT_TRUE(images_match(label("plain", GetParam()), plain.image, reference.image, kReference));
}

TEST_P(Adaptive, TheMinimumOracleMatchesPlainSlicing) {
    const Frame plain = render("adaptive", blob_scene(GetParam(), 0, OracleMode::None));
    const Frame minimum = render("adaptive", blob_scene(GetParam(), 3, OracleMode::Minimum));
    std::cout << "[adaptive] " << label("minimum", GetParam()) << ": " << minimum.stats.samples
              << " samples, " << minimum.stats.syntheses << " syntheses against plain "
              << plain.stats.samples << "\n";
    // The worst case: every level-0 sample of plain slicing, and the coarse levels' on top.
    EXPECT_GT(minimum.stats.samples, plain.stats.samples);
    EXPECT_GT(minimum.stats.syntheses, 0u);
    EXPECT_TRUE(
        images_match(label("minimum", GetParam()), minimum.image, plain.image, kSameIntegral));
}

TEST_P(Adaptive, TheDataOracleSkipsSamplesAndMatchesTheReference) {
    const Scene scene = blob_scene(GetParam(), 3, OracleMode::Data);
    const Frame plain = render("adaptive", blob_scene(GetParam(), 0, OracleMode::None));
    const Frame data = render("adaptive", scene);
    const Frame reference = render("reference", scene);
    std::cout << "[adaptive] " << label("data", GetParam()) << ": " << data.stats.samples
              << " samples (" << 100.0 * double(data.stats.samples) / double(plain.stats.samples)
              << " % of plain slicing), " << data.stats.syntheses << " syntheses, "
              << data.stats.fragments << " fragments; oracle " << data.stats.oracle_ms << " ms\n";
    EXPECT_LT(data.stats.samples, plain.stats.samples * 85 / 100); // measured: 75-77 %
    EXPECT_GT(data.stats.syntheses, 0u);
    EXPECT_GT(data.stats.oracle_ms, 0.0);
    EXPECT_TRUE(images_match(label("data", GetParam()), data.image, reference.image, kReference));
}

TEST_P(Adaptive, HonoursClipPlanesAndEarlyTermination) {
    Scene scene = blob_scene(GetParam(), 3, OracleMode::Data);
    scene.volumes[0].clip_planes.push_back(
        {{1.0, -2.0, 0.0}, glm::normalize(glm::dvec3(1, 0.4, -0.3))});
    scene.volumes[0].tf = TransferFunction(
        {{0.0, {0.0, 0.0, 0.0, 0.0}}, {0.2, {0.9, 0.5, 0.2, 0.0}}, {1.0, {1.0, 0.9, 0.6, 1.0}}},
        1.0);
    scene.render.early_termination = true;
    const Frame data = render("adaptive", scene);
    const Frame reference = render("reference", scene);
    EXPECT_TRUE(images_match(label("clip", GetParam()), data.image, reference.image, kReference));
}

INSTANTIATE_TEST_SUITE_P(, Adaptive,
                         ::testing::Values(Case{0, Projection::Perspective},
                                           Case{0, Projection::Orthographic},
                                           Case{16, Projection::Perspective}));

// On llvmpipe one SIMD group takes a tile without barriers while the walk fits the loop
// budget; a walk of about 2000 slices does not (about 40 turns a slice there), and takes the
// other mapping, one invocation a pixel with barriers (a GPU's): it too matches the reference.
TEST(AdaptiveScene, ALongWalkMatchesTheReference) {
    Scene scene = blob_scene({0, Projection::Perspective}, 3, OracleMode::Data);
    scene.width = scene.height = 64;
    scene.render.step = 0.035;
    const Frame data = render("adaptive", scene);
    const Frame reference = render("reference", scene);
    EXPECT_TRUE(images_match("adaptive-long-walk", data.image, reference.image, kReference));
}

// lmax 4, the largest: tiles of 16 x 16 pixels, a pyramid of four levels.
TEST(AdaptiveScene, TheLargestLmaxMatchesTheReference) {
    const Scene scene =
        blob_scene({0, Projection::Perspective}, kMaxAdaptiveLmax, OracleMode::Data);
    const Frame data = render("adaptive", scene);
    const Frame reference = render("reference", scene);
    EXPECT_GT(data.stats.syntheses, 0u);
    EXPECT_TRUE(images_match("adaptive-lmax4", data.image, reference.image, kReference));
}

TEST(AdaptiveScene, DrawsOneVolumeAndNoMeshes) {
    auto v = blob_volume({16, 16, 16}, {1.0, 1.0, 1.0}, 1);
    const Scene two = test_scene({centred_volume(v, {0, 1, 0}, 0.0, {1, 1, 1}, 0.3),
                                  centred_volume(v, {0, 1, 0}, 30.0, {1, 1, 1}, 0.3)});
    auto renderer = make_renderer("adaptive");
    try {
        renderer->set_scene(two);
        FAIL() << "two volumes accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("raycast"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace volfuse::testing
