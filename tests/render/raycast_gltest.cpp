// The single-pass GL raycaster against the CPU reference on small procedural scenes.
//
// Tolerances: the raycaster samples each ray at step midpoints (0.5 world units, half a
// voxel) in single precision with the driver's trilinear filtering (8-bit fixed-point
// weights on llvmpipe and most GPUs) and a linearly filtered 4096-entry TF texture; the
// reference integrates in double precision with a step 8x finer. The issue asks for
// PSNR >= 40 dB (RMSE <= 0.01); we also bound the share of pixels off by more than 4/255
// to 2%, so that a localised error (a seam, a wrong box face) cannot hide in a good mean.
#include <gtest/gtest.h>

#include <volfuse/renderer.hpp>

#include "scenes.hpp"
#include "testing.hpp"

namespace volfuse::testing {
namespace {

constexpr ImageTolerance kTolerance{40.0, 0.02, 4.0 / 255.0};

void expect_matches_reference(const std::string& name, const Scene& scene) {
    auto gl = make_renderer("raycast");
    gl->set_scene(scene);
    const Frame actual = gl->render(scene.camera);
    auto ref = make_renderer("reference");
    ref->set_scene(scene);
    const Frame expected = ref->render(scene.camera);
    EXPECT_GT(actual.stats.samples, 0u);
    EXPECT_TRUE(images_match(name, actual.image, expected.image, kTolerance));
    // Not a blank picture: some pixels must differ from the background by a lot.
    int lit = 0;
    for (const glm::vec4& p : expected.image.pixels)
        lit += std::abs(p.r - float(scene.background.r)) > 0.1f;
    EXPECT_GT(lit, int(expected.image.pixels.size() / 20)) << name << ": scene is nearly empty";
}

TEST(Raycast, OneVolume) {
    auto v = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 1);
    expect_matches_reference("raycast-one",
                             test_scene({centred_volume(v, {0, 1, 0}, 0.0, {1.0, 0.6, 0.3}, 0.3)}));
}

TEST(Raycast, RotatedAnisotropicVolume) {
    auto v = blob_volume({40, 30, 16}, {1.2, 1.6, 3.0}, 2);
    expect_matches_reference("raycast-rotated", test_scene({centred_volume(v, {1.0, 2.0, 0.5}, 37.0,
                                                                           {0.3, 0.8, 1.0}, 0.4)}));
}

TEST(Raycast, TwoOverlappingVolumesOfDifferentResolution) {
    auto a = blob_volume({56, 56, 56}, {1.0, 1.0, 1.0}, 3);
    auto b = blob_volume({20, 28, 16}, {2.5, 1.5, 2.0}, 4);
    expect_matches_reference(
        "raycast-two", test_scene({centred_volume(a, {0, 0, 1}, 10.0, {1.0, 0.5, 0.2}, 0.2),
                                   centred_volume(b, {1, 1, 0}, 50.0, {0.2, 0.6, 1.0}, 0.5)}));
}

TEST(Raycast, ShadingOn) {
    auto v = blob_volume({48, 40, 32}, {1.0, 1.2, 1.5}, 5);
    SceneVolume sv = centred_volume(v, {0, 1, 1}, 25.0, {0.9, 0.8, 0.7}, 0.6);
    sv.shading.enabled = true;
    expect_matches_reference("raycast-shaded", test_scene({sv}));
}

TEST(Raycast, Orthographic) {
    auto v = blob_volume({32, 48, 40}, {1.5, 1.0, 1.2}, 6);
    expect_matches_reference("raycast-ortho",
                             test_scene({centred_volume(v, {1, 0, 0}, 20.0, {0.5, 1.0, 0.5}, 0.5)},
                                        Projection::Orthographic));
}

TEST(Raycast, EarlyTermination) {
    // Both renderers stop at A >= 0.99, at slightly different depths: at most 0.01 of
    // the remaining light differs, which the tolerance covers.
    auto v = blob_volume({48, 48, 48}, {1.0, 1.0, 1.0}, 7);
    Scene scene = test_scene({centred_volume(v, {0, 1, 0}, 15.0, {1.0, 1.0, 0.8}, 0.95)});
    scene.render.early_termination = true;
    expect_matches_reference("raycast-early-termination", scene);
}

TEST(Raycast, EyeInsideVolume) {
    // The ray-start trim by occupied faces must switch off when the eye is inside.
    auto v = blob_volume({48, 48, 48}, {2.0, 2.0, 2.0}, 8);
    Scene scene = test_scene({centred_volume(v, {0, 1, 0}, 0.0, {0.8, 0.9, 1.0}, 0.2)});
    scene.camera.eye = {5.0, 3.0, 20.0};
    expect_matches_reference("raycast-eye-inside", scene);
}

} // namespace
} // namespace volfuse::testing
